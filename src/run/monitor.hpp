// One measurement of a [[monitors]] table: its columns (after "t") and their
// values now. Built and validated by its kind's factory (monitor_kinds.hpp);
// scheduled, written and averaged by the MonitorSet (monitor_set.hpp).
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config.hpp"
#include "domain.hpp"
#include "fluid_fields.hpp"
#include "particle_store.hpp"
#include "wall_loads.hpp"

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
  // A monitor of the DEM walls (kind wall_force) reads the loads the spheres
  // put on them instead: the MonitorSet calls measure_walls() for it.
  virtual bool reads_walls() const { return false; }
  virtual std::vector<double> measure_walls(const dem::WallLoads& /*loads*/) const {
    throw std::logic_error("measure_walls of a monitor that reads no walls");
  }
  // Fixed facts for summary.json (e.g. the probe points); nothing by default.
  virtual void describe(nlohmann::json& /*entry*/) const {}
};

}  // namespace laden::run
