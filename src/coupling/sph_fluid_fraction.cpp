#include "sph_fluid_fraction.hpp"

#include <algorithm>
#include <cmath>

namespace laden::coupling {

SphFluidFraction::SphFluidFraction(const sph::Kernel& kernel, const Domain& domain, WallCorrection correction,
                                   double min_fraction)
    : kernel_(kernel),
      domain_(domain),
      correction_(correction),
      min_fraction_(min_fraction),
      gamma_(kernel, domain.dimension) {}

double SphFluidFraction::wall_factor(const Vec3& x) const {
  if (correction_ == WallCorrection::none) return 1.0;
  double factor = 1.0;
  for (const auto& wall : domain_.walls) {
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
  std::visit(
      [&](const auto& k) {
        const double support2 = k.support() * k.support();
#pragma omp parallel for schedule(dynamic, 256)
        for (std::ptrdiff_t a = 0; a < n; ++a) {
          double solid = 0.0;  // sum_i V_i W_ai
          for (std::uint32_t i : pairs.solids_of(a)) {
            const double r2 = norm2(domain_.minimum_image(fluid[a] - solids[i]));
            if (r2 < support2) solid += solid_volume[i] * k.value(std::sqrt(r2));
          }
          if (solid > 0.0) solid /= wall_factor(fluid[a]);  // eq:fluid-fraction-boundary
          eps[a] = std::max(min_fraction_, 1.0 - solid);
        }
      },
      kernel_);
}

}  // namespace laden::coupling
