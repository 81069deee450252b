#include "sph_solid_sampling.hpp"

#include <cmath>

#include "fluid_solid_lanes.hpp"
#include "sph_kernel_batch.hpp"

namespace laden::coupling {

void sample_fluid_at_solids(const sph::Kernel& kernel, int lanes, const Domain& domain,
                            const sph::FluidParticles& fluid,
                            std::span<const double> eps, std::span<const Vec3> solids, const FluidSolidPairs& pairs,
                            std::vector<SolidSample>& samples, std::vector<double>* pair_weights) {
  const auto n = static_cast<std::ptrdiff_t>(solids.size());
  samples.resize(solids.size());
  if (pair_weights) pair_weights->resize(pairs.pair_count());  // every entry is written
  double* stored = pair_weights ? pair_weights->data() : nullptr;
  // V_a = m_a / rho_bar_a once per fluid particle, not once per pair.
  std::vector<double> volume(fluid.owned());
  const auto nf = static_cast<std::ptrdiff_t>(fluid.owned());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t a = 0; a < nf; ++a) volume[a] = fluid.mass[a] / fluid.density[a];
  const sph::PeriodicImages images = periodic_images(domain);
  std::visit(
      [&](const auto& k) {
#pragma omp parallel
        {
          KernelBatch batch;
#pragma omp for schedule(dynamic, 16)
          for (std::ptrdiff_t i = 0; i < n; ++i) {
            const auto partners = pairs.fluids_of(i);
            const std::size_t first = partners.data() - pairs.fluids_of(0).data();
            const std::size_t m = partners.size();
            double* weights = stored ? stored + first : (batch.reserve(m), batch.w.data());
            const SampleSums sums = sample_sums(lanes, k, solids[i], fluid.position.data(), partners.data(), m,
                                                images, volume.data(), eps.data(), fluid.velocity.data(), weights);
            const double weight = sums.weight, fraction = sums.fraction;
            const Vec3 velocity = sums.velocity;
            SolidSample s;
            s.weight = weight;
            if (weight > 0.0) {
              s.fluid_fraction = fraction / weight;
              s.fluid_velocity = velocity / weight;
            }
            samples[i] = s;
          }
        }
      },
      kernel);
}

}  // namespace laden::coupling
