// The run loop: advance, sample series.csv, write VTK frames and checkpoints,
// print progress with an ETA, and finish with summary.json.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "simulation.hpp"

namespace laden::run {

struct RunOptions {
  std::string case_name;
  std::string version;
  int threads = 1;
  std::optional<std::filesystem::path> restart;  // checkpoint to continue from
  bool quiet = false;                            // no progress lines on stdout
};

// Runs to the end time. Returns an exit code: ok, or numerical_failure after a
// NumericalError (the last good checkpoint is left in place). Throws InputError
// for a checkpoint that does not fit the case.
int run_to_end(Simulation& simulation, const Config& config, io::OutputDir& out, const RunOptions& options);

}  // namespace laden::run
