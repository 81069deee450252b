#include "sampling.hpp"

#include <cmath>

namespace laden::sph {

FluidSampler::FluidSampler(const Kernel& kernel, const Domain& domain, const FluidParticles& particles)
    : kernel_(kernel), particles_(particles), cells_(domain, kernel_support(kernel)) {
  cells_.build(particles_.position);
}

FluidSample FluidSampler::at(const Vec3& x) const {
  FluidSample s;
  s.fluid_fraction = 0.0;
  const auto& p = particles_;
  std::visit(
      [&](const auto& k) {
        cells_.for_each_near(x, k.support(), [&](std::uint32_t a, const Vec3&, double r2) {
          const double w = p.volume(a) * k.value(std::sqrt(r2));
          s.weight += w;
          s.fluid_fraction += w * p.fluid_fraction[a];
          s.velocity += w * p.velocity[a];
          s.pressure += w * p.pressure[a];
          s.density += w * p.density[a];
        });
      },
      kernel_);
  if (s.weight > 0.0) {
    s.fluid_fraction /= s.weight;
    s.velocity /= s.weight;
    s.pressure /= s.weight;
    s.density /= s.weight;
  } else {
    s.fluid_fraction = 1.0;
  }
  return s;
}

}  // namespace laden::sph
