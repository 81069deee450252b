#include "sph_dem_probe.hpp"

#include <cmath>

namespace laden::run {

namespace {

double offset_along(const Domain& domain, int axis, double x, double level) {
  double d = x - level;
  if (domain.periodic[axis]) {
    const double L = domain.hi[axis] - domain.lo[axis];
    d -= L * std::round(d / L);
  }
  return d;
}

}  // namespace

Vec3 slab_mean_velocity(const sph::FluidParticles& fluid, const Domain& domain, int axis, double level,
                        double thickness) {
  Vec3 sum;
  double volume = 0.0;
  for (std::size_t a = 0; a < fluid.owned(); ++a) {
    if (std::abs(offset_along(domain, axis, fluid.position[a][axis], level)) >= 0.5 * thickness) continue;
    const double v = fluid.volume(a);
    sum += v * fluid.velocity[a];
    volume += v;
  }
  return volume > 0.0 ? sum / volume : Vec3{};
}

double slab_mean_fluid_fraction(const sph::FluidParticles& fluid, const Domain& domain, int axis, double level,
                                double thickness) {
  double sum = 0.0, volume = 0.0;
  for (std::size_t a = 0; a < fluid.owned(); ++a) {
    if (std::abs(offset_along(domain, axis, fluid.position[a][axis], level)) >= 0.5 * thickness) continue;
    const double v = fluid.volume(a);
    sum += v * fluid.fluid_fraction[a];
    volume += v;
  }
  return volume > 0.0 ? sum / volume : std::nan("");
}

double slab_mean_pressure(const sph::FluidParticles& fluid, const Domain& domain, int axis, double level,
                          double thickness) {
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t a = 0; a < fluid.owned(); ++a) {
    if (std::abs(offset_along(domain, axis, fluid.position[a][axis], level)) >= 0.5 * thickness) continue;
    sum += fluid.pressure[a];
    ++count;
  }
  return count > 0 ? sum / count : std::nan("");
}

double fluid_volume_of(const sph::FluidParticles& fluid) {
  double v = 0.0;
  for (std::size_t a = 0; a < fluid.owned(); ++a) v += fluid.volume(a);
  return v;
}

}  // namespace laden::run
