// Fluid fraction at each fluid particle from the solids in its support:
//   eq:fluid-fraction            eps_a = 1 - sum_i V_i W_ai
//   eq:fluid-fraction-boundary   eps_a = 1 - sum_i V_i W_ai / Gamma_a   (near walls)
// Gamma_a (sph_wall_kernel_fraction.hpp) is the part of a's support inside
// the container; coupling.wall_correction picks the nearest wall (the
// paper), the product over the walls in reach, or none. eps_a is kept above
// coupling.min_fluid_fraction.
#pragma once
#include <span>
#include <vector>

#include "coupling_settings.hpp"
#include "domain.hpp"
#include "kernel.hpp"
#include "sph_solid_pairs.hpp"
#include "sph_wall_kernel_fraction.hpp"

namespace laden::coupling {

class SphFluidFraction {
 public:
  // lanes: the build of the W_ai loop (fluid_solid_lanes.hpp), 2, 4 or 8.
  SphFluidFraction(const sph::Kernel& kernel, const Domain& domain, WallCorrection correction, double min_fraction,
                   int lanes);

  // eps for every fluid particle of the pair list.
  void compute(std::span<const Vec3> fluid, std::span<const Vec3> solids, std::span<const double> solid_volume,
               const FluidSolidPairs& pairs, std::vector<double>& eps) const;
  // Gamma_a at a point.
  double wall_factor(const Vec3& x) const;

 private:
  sph::Kernel kernel_;
  Domain domain_;
  WallCorrection correction_;
  double min_fraction_;
  int lanes_;
  WallKernelFraction gamma_;
};

}  // namespace laden::coupling
