#include "sph_force_distribution.hpp"

#include <cmath>

namespace laden::coupling {

void distribute_to_fluid(const sph::Kernel& kernel, const Domain& domain, const sph::FluidParticles& fluid,
                         std::span<const Vec3> solids, std::span<const SolidSample> samples,
                         std::span<const Vec3> interaction, const FluidSolidPairs& pairs, std::vector<Vec3>& force) {
  const auto n = static_cast<std::ptrdiff_t>(fluid.owned());
  force.assign(fluid.owned(), Vec3{});
  std::visit(
      [&](const auto& k) {
        const double support2 = k.support() * k.support();
#pragma omp parallel for schedule(dynamic, 256)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
          const auto partners = pairs.solids_of(a);
          if (partners.empty()) continue;
          const double volume = fluid.mass[a] / fluid.density[a];
          Vec3 f;
          for (std::uint32_t i : partners) {
            if (!(samples[i].weight > 0.0)) continue;
            const double r2 = norm2(domain.minimum_image(fluid.position[a] - solids[i]));
            if (r2 >= support2) continue;
            f -= (volume * k.value(std::sqrt(r2)) / samples[i].weight) * interaction[i];
          }
          force[a] = f;
        }
      },
      kernel);
}

}  // namespace laden::coupling
