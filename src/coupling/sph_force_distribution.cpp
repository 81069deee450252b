#include "sph_force_distribution.hpp"

#include <cmath>

#include "fluid_solid_lanes.hpp"
#include "sph_kernel_batch.hpp"

namespace laden::coupling {

namespace {

// F_int,i / S_i for every solid (0 for a solid without fluid in reach): one
// division per solid instead of one per pair.
std::vector<Vec3> force_per_weight(std::span<const SolidSample> samples, std::span<const Vec3> interaction) {
  std::vector<Vec3> scale(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (samples[i].weight > 0.0) scale[i] = interaction[i] / samples[i].weight;
  return scale;
}

}  // namespace

void distribute_to_fluid(const sph::Kernel& kernel, const Domain& domain, const sph::FluidParticles& fluid,
                         std::span<const Vec3> solids, std::span<const SolidSample> samples,
                         std::span<const Vec3> interaction, const FluidSolidPairs& pairs, std::vector<Vec3>& force) {
  const auto n = static_cast<std::ptrdiff_t>(fluid.owned());
  force.assign(fluid.owned(), Vec3{});
  const std::vector<Vec3> scale = force_per_weight(samples, interaction);
  const int lanes = sph::lane_width(0);
  const sph::PeriodicImages images = periodic_images(domain);
  std::visit(
      [&](const auto& k) {
#pragma omp parallel
        {
          KernelBatch batch;
#pragma omp for schedule(dynamic, 256)
          for (std::ptrdiff_t a = 0; a < n; ++a) {
            const auto partners = pairs.solids_of(a);
            if (partners.empty()) continue;
            const std::size_t m = partners.size();
            batch.reserve(m);
            // W as the sampling evaluates it, bit for bit (0 beyond the support).
            kernel_weights(lanes, k, fluid.position[a], solids.data(), partners.data(), m, images, batch.w.data());
            const double volume = fluid.mass[a] / fluid.density[a];
            Vec3 f;
            for (std::size_t j = 0; j < m; ++j) {
              const std::uint32_t i = partners[j];
              if (!(samples[i].weight > 0.0) || batch.w[j] == 0.0) continue;
              f -= (volume * batch.w[j]) * scale[i];
            }
            force[a] = f;
          }
        }
      },
      kernel);
}

void distribute_to_fluid(std::size_t fluid_count, std::span<const double> pair_weights,
                         std::span<const SolidSample> samples, std::span<const Vec3> interaction,
                         const FluidSolidPairs& pairs, std::vector<Vec3>& force) {
  const auto n = static_cast<std::ptrdiff_t>(fluid_count);
  force.assign(fluid_count, Vec3{});
  const std::vector<Vec3> scale = force_per_weight(samples, interaction);
  const double* weight = pair_weights.data();
  const Vec3* per_weight = scale.data();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t a = 0; a < n; ++a) {
    const auto partners = pairs.solids_of(a);
    const auto slots = pairs.solid_major_index_of(a);
    Vec3 f;
    for (std::size_t j = 0; j < partners.size(); ++j) {
      f -= weight[slots[j]] * per_weight[partners[j]];  // 0 outside the support
    }
    force[a] = f;
  }
}

}  // namespace laden::coupling
