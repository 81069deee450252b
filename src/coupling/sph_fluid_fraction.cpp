#include "sph_fluid_fraction.hpp"

#include <algorithm>
#include <cmath>

#include "fluid_solid_lanes.hpp"
#include "sph_kernel_batch.hpp"

namespace laden::coupling {

SphFluidFraction::SphFluidFraction(const sph::Kernel& kernel, const Domain& domain, WallCorrection correction,
                                   double min_fraction, int lanes)
    : kernel_(kernel),
      domain_(domain),
      correction_(correction),
      min_fraction_(min_fraction),
      lanes_(lanes),
      gamma_(kernel, domain.dimension) {}

double SphFluidFraction::wall_factor(const Vec3& x) const {
  if (correction_ == WallCorrection::none) return 1.0;
  double factor = 1.0;
  for (const auto& wall : domain_.walls) {
    if (!fluid_sees(wall.kind)) continue;  // a DEM-only plane: the fluid passes
    const double d = wall.signed_distance(x);
    if (d >= gamma_.reach()) continue;
    const double g = gamma_.at(d);
    factor = correction_ == WallCorrection::product ? factor * g : std::min(factor, g);
  }
  return factor;
}

void SphFluidFraction::compute(std::span<const Vec3> fluid, std::span<const Vec3> solids,
                               std::span<const double> solid_volume, const FluidSolidPairs& pairs,
                               std::vector<double>& eps) const {
  const auto n = static_cast<std::ptrdiff_t>(fluid.size());
  eps.resize(fluid.size());
  const sph::PeriodicImages images = periodic_images(domain_);
  std::visit(
      [&](const auto& k) {
#pragma omp parallel
        {
          KernelBatch batch;
#pragma omp for schedule(dynamic, 256)
          for (std::ptrdiff_t a = 0; a < n; ++a) {
            const auto partners = pairs.solids_of(a);
            const std::size_t m = partners.size();
            double solid = 0.0;  // sum_i V_i W_ai
            if (m > 0) {
              batch.reserve(m);
              kernel_weights(lanes_, k, fluid[a], solids.data(), partners.data(), m, images,
                             batch.w.data());  // 0 beyond the support
              for (std::size_t j = 0; j < m; ++j) solid += solid_volume[partners[j]] * batch.w[j];
            }
            if (solid > 0.0) solid /= wall_factor(fluid[a]);  // eq:fluid-fraction-boundary
            eps[a] = std::max(min_fraction_, 1.0 - solid);
          }
        }
      },
      kernel_);
}

}  // namespace laden::coupling
