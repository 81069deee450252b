// plane_average: means over the plane normal to `axis` at `level` (FVM) or the
// slab of `thickness` around it (SPH; FVM too when thickness is given):
// columns ux, uy, uz, p, eps. pressure_drop: the mean pressures p1 at level1
// and p2 at level2 and dp = p1 - p2.
#include <optional>

#include "monitor_geometry.hpp"
#include "monitor_kinds.hpp"

namespace laden::run {

namespace {

std::optional<double> thickness_of(const Config& table) {
  if (!table.has("thickness")) return std::nullopt;
  return table.real("thickness");
}

class PlaneAverageMonitor final : public Monitor {
 public:
  PlaneAverageMonitor(int axis, double level, std::optional<double> thickness)
      : axis_(axis), level_(level), thickness_(thickness) {}
  std::vector<std::string> columns() const override { return {"ux", "uy", "uz", "p", "eps"}; }
  std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore*) const override {
    if (!fluid) throw std::logic_error("plane_average monitor observed without a fluid");
    const FluidPlaneValues v = fluid->plane_mean(axis_, level_, thickness_);
    return {v.velocity.x, v.velocity.y, v.velocity.z, v.pressure, v.fluid_fraction};
  }

 private:
  int axis_;
  double level_;
  std::optional<double> thickness_;
};

class PressureDropMonitor final : public Monitor {
 public:
  PressureDropMonitor(int axis, double level1, double level2, std::optional<double> thickness)
      : axis_(axis), level1_(level1), level2_(level2), thickness_(thickness) {}
  std::vector<std::string> columns() const override { return {"p1", "p2", "dp"}; }
  std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore*) const override {
    if (!fluid) throw std::logic_error("pressure_drop monitor observed without a fluid");
    const double p1 = fluid->plane_mean(axis_, level1_, thickness_).pressure;
    const double p2 = fluid->plane_mean(axis_, level2_, thickness_).pressure;
    return {p1, p2, p1 - p2};
  }

 private:
  int axis_;
  double level1_, level2_;
  std::optional<double> thickness_;
};

}  // namespace

std::unique_ptr<Monitor> make_plane_average_monitor(const Config& table, const MonitorContext& context) {
  const int axis = plane_axis(table, "axis", context.domain);
  const double level = level_inside(table, "level", axis, context.domain);
  return std::make_unique<PlaneAverageMonitor>(axis, level, thickness_of(table));
}

std::unique_ptr<Monitor> make_pressure_drop_monitor(const Config& table, const MonitorContext& context) {
  const int axis = plane_axis(table, "axis", context.domain);
  const double level1 = level_inside(table, "level1", axis, context.domain);
  const double level2 = level_inside(table, "level2", axis, context.domain);
  return std::make_unique<PressureDropMonitor>(axis, level1, level2, thickness_of(table));
}

}  // namespace laden::run
