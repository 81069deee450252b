// The SPH coupling kernel folded at a DEM-only plane (sph_plane_fold.hpp):
// a sphere resting on a distributor plate samples the fluid on its own side
// and gives its reaction to that side only; the fluid's eps stays unfolded.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sph_fluid_fraction.hpp"
#include "sph_force_distribution.hpp"
#include "sph_plane_fold.hpp"
#include "sph_solid_pairs.hpp"
#include "sph_solid_sampling.hpp"
#include "vector_units.hpp"

namespace laden::coupling {
namespace {

int lanes_here() { return sph_lanes_run(4, this_processor()) ? 4 : 2; }

constexpr double L = 0.048, s = 0.002, h = 0.004, plate_z = 0.024;

// A periodic box with a DEM-only plate normal to z through its middle.
Domain box_with_plate() {
  Domain d;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{L, L, L};
  d.periodic = {true, true, true};
  WallPlane plate;
  plate.name = "distributor";
  plate.point = Vec3{0, 0, plate_z};
  plate.normal = Vec3{0, 0, 1};
  plate.kind = WallKind::none;
  d.walls.push_back(plate);
  return d;
}

// Fluid on a cubic lattice of spacing s (volume s^3 each), rising at 1 m/s above the
// plate and at 5 m/s below it.
sph::FluidParticles fluid_lattice() {
  sph::FluidParticles fluid;
  const int n = static_cast<int>(std::lround(L / s));
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x{(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s};
        fluid.add(x, Vec3{0, 0, x.z > plate_z ? 1.0 : 5.0}, 1000.0, 1000.0 * s * s * s);
      }
  return fluid;
}

TEST(DemOnlyPlaneFold, MirrorsTheKernelOfASolidNearThePlate) {
  const Domain domain = box_with_plate();
  const sph::CubicSpline k(h, 3);
  const DemOnlyPlaneFold fold(domain, k.support());
  const Vec3 solid{0.01, 0.01, plate_z + 0.5 * h};
  EXPECT_TRUE(fold.near(solid));
  EXPECT_FALSE(fold.near(Vec3{0.01, 0.01, plate_z + 2.5 * h}));
  // The fluid particle 0.3 h above the solid: its image lies 2 d_i + 0.3 h = 1.3 h below the particle.
  const Vec3 up{0, 0, 0.3 * h};
  const double expected = k.value(0.3 * h) + k.value(1.3 * h);
  EXPECT_NEAR(fold.folded(k, k.value(0.3 * h), up, solid), expected, 1e-12 * expected);
  // Beyond the plate: nothing. Far along the plate: only the direct W (the image is out of reach).
  EXPECT_EQ(fold.folded(k, k.value(0.6 * h), Vec3{0, 0, -0.6 * h}, solid), 0.0);
  const Vec3 along{1.9 * h, 0, 0};
  const double mirrored = std::sqrt(1.9 * 1.9 + 4.0 * 0.25) * h;  // > 2h: out of the support
  EXPECT_GT(mirrored, k.support());
  EXPECT_EQ(fold.folded(k, k.value(1.9 * h), along, solid), k.value(1.9 * h));
  // Half a box from the plate, through the periodic faces too: not near.
  EXPECT_FALSE(fold.near(Vec3{0.01, 0.01, 0.001}));
}

TEST(DemOnlyPlaneFold, SphereOnThePlateSamplesAndPushesItsOwnSideOnly) {
  const Domain domain = box_with_plate();
  const auto kernel = sph::make_kernel("cubic_spline", h, 3);
  sph::FluidParticles fluid = fluid_lattice();
  const std::vector<Vec3> solids{{0.0201, 0.0193, plate_z + 0.001}};  // d = 2 mm, resting on the plate
  FluidSolidPairs pairs(domain, sph::kernel_support(kernel), 0.0005);
  pairs.build(std::span<const Vec3>(fluid.position), solids);
  std::vector<double> eps(fluid.size());
  for (std::size_t a = 0; a < fluid.size(); ++a) eps[a] = fluid.position[a].z > plate_z ? 0.7 : 1.0;

  // The sampling's Shepard weight sum_a V_a W~_ai is 1 to the lattice's
  // accuracy (s = h/2) with the fluid on the solid's side only: the solid
  // reads that side's velocity and fluid fraction, none of the other's.
  std::vector<SolidSample> samples;
  std::vector<double> weights;
  sample_fluid_at_solids(kernel, lanes_here(), domain, fluid, eps, solids, pairs, samples, &weights);
  EXPECT_NEAR(samples[0].weight, 1.0, 0.01);
  EXPECT_NEAR(samples[0].fluid_velocity.z, 1.0, 1e-12);
  EXPECT_NEAR(samples[0].fluid_fraction, 0.7, 1e-12);

  // F_int goes to the solid's side only, summing to -F_int; both distributions agree.
  const std::vector<Vec3> interaction{{0.0, 0.0, 1e-3}};
  std::vector<Vec3> by_kernel, by_weights;
  distribute_to_fluid(kernel, lanes_here(), domain, fluid, solids, samples, interaction, pairs, by_kernel);
  distribute_to_fluid(fluid.owned(), weights, samples, interaction, pairs, by_weights);
  Vec3 total;
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    total += by_kernel[a];
    EXPECT_EQ(by_kernel[a], by_weights[a]) << "fluid particle " << a;
    if (fluid.position[a].z < plate_z) {
      EXPECT_EQ(norm(by_kernel[a]), 0.0) << "fluid particle " << a;
    }
  }
  EXPECT_NEAR(total.z, -1e-3, 1e-15);
}

// The fluid's eps is not folded (a jump at the plate would jump the density
// of the fluid particles crossing it): it reaches through the plate smoothly.
TEST(DemOnlyPlaneFold, TheFluidFractionIsNotFolded) {
  const Domain domain = box_with_plate();
  const auto kernel = sph::make_kernel("cubic_spline", h, 3);
  sph::FluidParticles fluid = fluid_lattice();
  const double d = 0.002, V = std::numbers::pi / 6.0 * d * d * d;
  const std::vector<Vec3> solids{{0.0201, 0.0193, plate_z + 0.5 * d}};
  FluidSolidPairs pairs(domain, sph::kernel_support(kernel), 0.0005);
  pairs.build(std::span<const Vec3>(fluid.position), solids);
  std::vector<double> eps;
  SphFluidFraction(kernel, domain, WallCorrection::nearest, 0.01, lanes_here())
      .compute(fluid.position, solids, std::vector<double>{V}, pairs, eps);
  double below = 0.0;
  for (std::size_t a = 0; a < fluid.size(); ++a)
    if (fluid.position[a].z < plate_z) below += (1.0 - eps[a]) * s * s * s;
  EXPECT_GT(below / V, 0.2);  // the half-space integral of the cubic spline beyond 0.25 h: about 0.3
}

}  // namespace
}  // namespace laden::coupling
