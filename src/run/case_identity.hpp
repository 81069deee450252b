// The identity of a case that a checkpoint carries: every key in force except
// those that only control the running (how long, how often output is written,
// when a failing run gives up), so a run may be continued to a later end time
// or with other output intervals, but not into other physics or numerics.
#pragma once
#include <string>
#include <vector>

#include "config.hpp"

namespace laden::run {

// The keys left out of the identity:
//   case.name (checked on its own, with its own message), case.end_time,
//   case.output_interval, case.series_interval, case.checkpoint_interval,
//   case.progress_interval, coupling.analysis.end_at_clearance (when to end);
//   dem.max_contacts, fvm.divergence_courant, fvm.max_unconverged_solves,
//   sph.guard.max_density_deviation, sph.guard.max_speed_ratio (when a run
//   stops as failed: a failed run may be continued with wider limits).
// Threads, the output folder and --restart are options of the command line,
// not keys, and never part of it.
const std::vector<std::string>& run_control_keys();

// "key = value" lines, sorted, one per key in force (defaults included) that is
// not a run-control key; values as case.resolved.toml writes them (numbers in
// their shortest exact form), so two cases have the same text exactly when
// they set up the same run.
std::string case_identity(const Config& config);

// The keys whose lines differ between two identity texts, with both values,
// e.g. "fluid.viscosity (0.001 in the checkpoint, 0.002 now)"; at most `limit`.
std::vector<std::string> identity_differences(const std::string& checkpoint, const std::string& now,
                                              std::size_t limit = 5);

}  // namespace laden::run
