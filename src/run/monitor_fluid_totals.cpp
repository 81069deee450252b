// fluid_extent: the largest (side = "max") or smallest fluid coordinate along
// `axis`, one column named after both, e.g. z_max: the free-surface height or a
// surge front (SPH particle positions; the FVM grid has no free surface).
// energy: fluid_ke, solids_ke and their sum ke, J (0 for a phase the case lacks).
#include "monitor_geometry.hpp"
#include "monitor_kinds.hpp"
#include "monitor_solids_statistics.hpp"

namespace laden::run {

namespace {

class FluidExtentMonitor final : public Monitor {
 public:
  FluidExtentMonitor(int axis, bool max_side) : axis_(axis), max_side_(max_side) {}
  std::vector<std::string> columns() const override { return {axis_name(axis_) + (max_side_ ? "_max" : "_min")}; }
  std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore*) const override {
    if (!fluid) throw std::logic_error("fluid_extent monitor observed without a fluid");
    return {fluid->extent(axis_, max_side_)};
  }

 private:
  int axis_;
  bool max_side_;
};

class EnergyMonitor final : public Monitor {
 public:
  EnergyMonitor(bool fluid, bool solids) : fluid_(fluid), solids_(solids) {}
  std::vector<std::string> columns() const override { return {"fluid_ke", "solids_ke", "ke"}; }
  std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore* solids) const override {
    if (fluid_ && !fluid) throw std::logic_error("energy monitor observed without its fluid");
    if (solids_ && !solids) throw std::logic_error("energy monitor observed without its spheres");
    const double f = fluid_ ? fluid->kinetic_energy() : 0.0;
    const double s = solids_ ? solids_kinetic_energy(*solids) : 0.0;
    return {f, s, f + s};
  }

 private:
  bool fluid_, solids_;
};

}  // namespace

std::unique_ptr<Monitor> make_fluid_extent_monitor(const Config& table, const MonitorContext& context) {
  const int axis = plane_axis(table, "axis", context.domain);
  return std::make_unique<FluidExtentMonitor>(axis, !table.has("side") || table.string("side") == "max");
}

std::unique_ptr<Monitor> make_energy_monitor(const Config&, const MonitorContext& context) {
  return std::make_unique<EnergyMonitor>(context.fluid_method != "none", context.has_solids);
}

}  // namespace laden::run
