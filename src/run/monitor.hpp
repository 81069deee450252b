// One measurement of a [[monitors]] table: its columns (after "t") and their
// values now. Built and validated by its kind's factory (monitor_kinds.hpp);
// scheduled, written and averaged by the MonitorSet (monitor_set.hpp).
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config.hpp"
#include "domain.hpp"
#include "fluid_fields.hpp"
#include "particle_store.hpp"

namespace laden::run {

// What a monitor's validation may know of the case.
struct MonitorContext {
  const Config& config;      // the whole case (case.*, solids.*, ...)
  const Domain& domain;
  std::string fluid_method;  // "none", "sph" or "fvm"
  bool has_solids = false;   // the case defines spheres
};

class Monitor {
 public:
  virtual ~Monitor() = default;
  virtual std::vector<std::string> columns() const = 0;
  // Values in the order of columns(). fluid is null for fluid.method = "none",
  // solids null for a case without spheres; a monitor is only built where what
  // it reads exists, so a null it needs is a caller's bug (std::logic_error).
  virtual std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore* solids) const = 0;
  // Fixed facts for summary.json (e.g. the probe points); nothing by default.
  virtual void describe(nlohmann::json& /*entry*/) const {}
};

}  // namespace laden::run
