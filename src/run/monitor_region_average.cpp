// region_average: volume means in the box [lo, hi].
// Fluid columns (with a fluid): eps; us_x, us_y, us_z, the superficial
// velocity (volume mean of eps u); ui_x, ui_y, ui_z, the interstitial velocity
// us / eps (FluidFields::box_mean). Solid columns (with spheres), counting the
// spheres whose centres lie in the box: solid_fraction = sum V_i / V_box;
// vs_x, vs_y, vs_z, their mass-weighted mean velocity (NaN with none).
#include "monitor_geometry.hpp"
#include "monitor_kinds.hpp"
#include "monitor_solids_statistics.hpp"

namespace laden::run {

namespace {

class RegionAverageMonitor final : public Monitor {
 public:
  RegionAverageMonitor(Vec3 lo, Vec3 hi, int dimension, bool fluid, bool solids)
      : lo_(lo), hi_(hi), box_(SphereSelection::box(lo, hi, dimension)), fluid_(fluid), solids_(solids) {}

  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    if (fluid_) c = {"eps", "us_x", "us_y", "us_z", "ui_x", "ui_y", "ui_z"};
    if (solids_) c.insert(c.end(), {"solid_fraction", "vs_x", "vs_y", "vs_z"});
    return c;
  }

  std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore* solids) const override {
    std::vector<double> v;
    if (fluid_) {
      if (!fluid) throw std::logic_error("region_average monitor observed without its fluid");
      const FluidBoxValues f = fluid->box_mean(lo_, hi_);
      v = {f.fluid_fraction,         f.superficial_velocity.x,  f.superficial_velocity.y, f.superficial_velocity.z,
           f.interstitial_velocity.x, f.interstitial_velocity.y, f.interstitial_velocity.z};
    }
    if (solids_) {
      if (!solids) throw std::logic_error("region_average monitor observed without its spheres");
      double volume = 0.0;
      for (std::size_t i = 0; i < solids->owned(); ++i)
        if (box_.contains(*solids, i)) volume += solids->volume[i];
      const Vec3 size = hi_ - lo_;
      const Vec3 u = solids_statistics(*solids, box_, BedDirection{}, std::nullopt).mean_velocity;
      v.insert(v.end(), {volume / (size.x * size.y * size.z), u.x, u.y, u.z});
    }
    return v;
  }

 private:
  Vec3 lo_, hi_;
  SphereSelection box_;
  bool fluid_, solids_;
};

}  // namespace

std::unique_ptr<Monitor> make_region_average_monitor(const Config& table, const MonitorContext& context) {
  const auto [lo, hi] = box_inside(table, context.domain);
  return std::make_unique<RegionAverageMonitor>(lo, hi, context.domain.dimension, context.fluid_method != "none",
                                                context.has_solids);
}

}  // namespace laden::run
