#include "sph_solid_sampling.hpp"

#include <cmath>

namespace laden::coupling {

void sample_fluid_at_solids(const sph::Kernel& kernel, const Domain& domain, const sph::FluidParticles& fluid,
                            std::span<const double> eps, std::span<const Vec3> solids, const FluidSolidPairs& pairs,
                            std::vector<SolidSample>& samples) {
  const auto n = static_cast<std::ptrdiff_t>(solids.size());
  samples.resize(solids.size());
  std::visit(
      [&](const auto& k) {
        const double support2 = k.support() * k.support();
#pragma omp parallel for schedule(dynamic, 16)
        for (std::ptrdiff_t i = 0; i < n; ++i) {
          double weight = 0.0, fraction = 0.0;
          Vec3 velocity;
          for (std::uint32_t a : pairs.fluids_of(i)) {
            const double r2 = norm2(domain.minimum_image(fluid.position[a] - solids[i]));
            if (r2 >= support2) continue;
            const double w = fluid.mass[a] / fluid.density[a] * k.value(std::sqrt(r2));
            weight += w;
            fraction += w * eps[a];
            velocity += w * fluid.velocity[a];
          }
          SolidSample s;
          s.weight = weight;
          if (weight > 0.0) {
            s.fluid_fraction = fraction / weight;
            s.fluid_velocity = velocity / weight;
          }
          samples[i] = s;
        }
      },
      kernel);
}

}  // namespace laden::coupling
