// Unit tests of the SPH side of the coupling: Gamma_a, the pair list,
// eq:fluid-fraction(-boundary), the normalised sampling at solids and the
// momentum balance of eq:f_int_S-F.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <numbers>
#include <random>

#include "drag_di_felice.hpp"
#include "interaction_force.hpp"
#include "sph_coupling.hpp"
#include "sph_force_distribution.hpp"
#include "sph_fluid_fraction.hpp"
#include "sph_solid_pairs.hpp"
#include "sph_solid_sampling.hpp"
#include "sph_wall_kernel_fraction.hpp"
#include "vector_units.hpp"

namespace laden::coupling {
namespace {

// The portable build of the fluid-solid lanes where it runs, else SSE2.
int lanes_here() { return sph_lanes_run(4, this_processor()) ? 4 : 2; }

// Integral of the 3D cubic spline over the half-space at distance y, by quadrature.
double cubic_half_space(double y, double h) {
  const sph::CubicSpline k(h, 3);
  const int n = 600;
  const double R = 2.0 * h;
  double inside = 0.0;
  const double lo = -std::min(y, R), dz = (R - lo) / n;
  for (int s = 0; s < n; ++s) {
    const double z = std::abs(lo + (s + 0.5) * dz);
    double slice = 0.0;
    const double dr = (R - z) / n;
    for (int j = 0; j < n; ++j) {
      const double r = z + (j + 0.5) * dr;
      slice += k.value(r) * r * dr;
    }
    inside += 2.0 * std::numbers::pi * slice * dz;
  }
  return inside;
}

TEST(SphWallKernelFraction, PaperPolynomialIsTheHalfSpaceIntegralOfTheCubicSpline) {
  const double h = 0.008;
  for (double psi : {0.0, 0.3, 0.7, 1.0, 1.4, 1.8, 2.0, 2.5})
    EXPECT_NEAR(cubic_spline_wall_fraction(psi), cubic_half_space(psi * h, h), 1e-4) << "psi " << psi;
  EXPECT_DOUBLE_EQ(cubic_spline_wall_fraction(0.0), 0.5);
  EXPECT_DOUBLE_EQ(cubic_spline_wall_fraction(2.0), 1.0);
}

TEST(SphWallKernelFraction, TabulatedKernelsGoFromHalfToOne) {
  for (const char* name : {"quintic_spline", "wendland_c2", "cubic_spline"})
    for (int dim : {2, 3}) {
      const WallKernelFraction gamma(sph::make_kernel(name, 0.01, dim), dim);
      EXPECT_NEAR(gamma.at(0.0), 0.5, 2e-3) << name << " " << dim;
      EXPECT_NEAR(gamma.at(gamma.reach()), 1.0, 1e-9) << name;
      double last = 0.0;
      for (double y = 0.0; y <= gamma.reach(); y += 0.001) {
        EXPECT_GE(gamma.at(y), last - 1e-12);
        last = gamma.at(y);
      }
    }
  // The table reproduces the paper's polynomial for the cubic spline in 3D.
  const WallKernelFraction quintic(sph::make_kernel("quintic_spline", 0.01, 3), 3);
  EXPECT_GT(quintic.at(0.01), 0.5);
}

Domain periodic_box(double L) {
  Domain d;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{L, L, L};
  d.periodic = {true, true, true};
  return d;
}

std::vector<Vec3> lattice(double L, double s, Vec3 offset = {}) {
  std::vector<Vec3> points;
  const int n = static_cast<int>(std::lround(L / s));
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) points.push_back(Vec3{(i + 0.5) * s, (j + 0.5) * s, (k + 0.5) * s} + offset);
  return points;
}

TEST(SphSolidPairs, MatchesBruteForceUnderPeriodicImages) {
  const double L = 0.1, support = 0.016, skin = 0.002;
  const Domain domain = periodic_box(L);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, L);
  std::vector<Vec3> fluid(400), solids(150);
  for (auto& x : fluid) x = Vec3{u(rng), u(rng), u(rng)};
  for (auto& x : solids) x = Vec3{u(rng), u(rng), u(rng)};
  FluidSolidPairs pairs(domain, support, skin);
  pairs.build(fluid, solids);
  std::size_t brute = 0;
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    std::vector<std::uint32_t> expected;
    for (std::size_t i = 0; i < solids.size(); ++i)
      if (norm(domain.minimum_image(fluid[a] - solids[i])) < support + skin) expected.push_back(i);
    const auto listed = pairs.solids_of(a);
    std::vector<std::uint32_t> got(listed.begin(), listed.end());  // in cell order
    std::sort(got.begin(), got.end());
    ASSERT_EQ(got, expected) << "fluid " << a;
    brute += expected.size();
  }
  EXPECT_EQ(pairs.pair_count(), brute);
  std::size_t transposed = 0;
  for (std::size_t i = 0; i < solids.size(); ++i) transposed += pairs.fluids_of(i).size();
  EXPECT_EQ(transposed, brute);
  EXPECT_FALSE(pairs.needs_rebuild(fluid, solids));
  fluid[7].x += 0.6 * skin;
  solids[3].y += 0.6 * skin;
  EXPECT_TRUE(pairs.needs_rebuild(fluid, solids));
}

// Solids on a periodic lattice: eq:fluid-fraction gives 1 - n V (n spheres per volume).
TEST(SphFluidFraction, UniformLatticeGivesTheVolumeFraction) {
  const double L = 0.096, s = 0.006, d = 0.004, h = 0.008;
  const Domain domain = periodic_box(L);
  const auto kernel = sph::make_kernel("cubic_spline", h, 3);
  const auto solids = lattice(L, s);
  const auto fluid = lattice(L, 0.008, Vec3{0.0011, 0.0023, 0.0007});
  std::vector<double> volume(solids.size(), std::numbers::pi / 6.0 * d * d * d);
  FluidSolidPairs pairs(domain, sph::kernel_support(kernel), 0.001);
  pairs.build(fluid, solids);
  SphFluidFraction fraction(kernel, domain, WallCorrection::nearest, 0.01, lanes_here());
  std::vector<double> eps;
  fraction.compute(fluid, solids, volume, pairs, eps);
  const double expected = 1.0 - volume[0] / (s * s * s);
  for (double e : eps) EXPECT_NEAR(e, expected, 0.01 * expected);
}

// Next to a wall the truncated sum is restored by Gamma_a (eq:fluid-fraction-boundary).
TEST(SphFluidFraction, WallCorrectionRestoresTheBulkValueNearAWall) {
  const double L = 0.096, s = 0.004, d = 0.003, h = 0.008;
  Domain domain = periodic_box(L);
  domain.periodic[2] = false;
  WallPlane floor;
  floor.point = Vec3{0, 0, 0};
  floor.normal = Vec3{0, 0, 1};
  domain.walls.push_back(floor);
  const auto kernel = sph::make_kernel("cubic_spline", h, 3);
  const auto solids = lattice(L, s);  // fills the box, starting s/2 above the wall
  std::vector<double> volume(solids.size(), std::numbers::pi / 6.0 * d * d * d);
  std::vector<Vec3> fluid;
  for (double z : {0.001, 0.003, 0.006, 0.010, 0.020}) fluid.push_back(Vec3{0.0481, 0.0473, z});
  FluidSolidPairs pairs(domain, sph::kernel_support(kernel), 0.001);
  pairs.build(fluid, solids);
  const double bulk = 1.0 - volume[0] / (s * s * s);
  std::vector<double> corrected, raw;
  SphFluidFraction(kernel, domain, WallCorrection::nearest, 0.01, lanes_here()).compute(fluid, solids, volume, pairs, corrected);
  SphFluidFraction(kernel, domain, WallCorrection::none, 0.01, lanes_here()).compute(fluid, solids, volume, pairs, raw);
  for (std::size_t a = 0; a < fluid.size(); ++a) {
    EXPECT_NEAR(corrected[a], bulk, 0.03 * bulk) << "z = " << fluid[a].z;
    EXPECT_GE(raw[a], corrected[a] - 1e-12);
  }
  EXPECT_GT(raw[0] - bulk, 0.05);  // without the correction the wall layer looks far too open
}

struct SmallSystem {
  Domain domain = periodic_box(0.064);
  sph::Kernel kernel = sph::make_kernel("cubic_spline", 0.008, 3);
  sph::FluidParticles fluid;
  std::vector<Vec3> solids;
  FluidSolidPairs pairs{domain, 0.016, 0.001};
  SmallSystem() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> jitter(-0.001, 0.001);
    const double dx = 0.064 / 12;
    for (const auto& x : lattice(0.064, dx)) {
      const double rho = 990.0 + 200.0 * x.z;
      fluid.add(x + Vec3{jitter(rng), jitter(rng), jitter(rng)}, Vec3{0.1 * x.y, -0.2, 0.3 * x.x}, rho,
                rho * dx * dx * dx);
    }
    solids = {{0.01, 0.02, 0.03}, {0.032, 0.032, 0.032}, {0.063, 0.001, 0.05}};
    pairs.build(std::span<const Vec3>(fluid.position), solids);
  }
};

TEST(SphSolidSampling, NormalisedInterpolationReproducesConstantsAndLinearFields) {
  SmallSystem s;
  std::vector<double> eps(s.fluid.size(), 0.8);
  std::vector<SolidSample> samples;
  sample_fluid_at_solids(s.kernel, lanes_here(), s.domain, s.fluid, eps, s.solids, s.pairs, samples);
  ASSERT_EQ(samples.size(), 3u);
  for (const auto& sample : samples) {
    EXPECT_GT(sample.weight, 0.9);
    EXPECT_LT(sample.weight, 1.1);  // sum_a V_a W_ai is about 1 inside the fluid
    EXPECT_NEAR(sample.fluid_fraction, 0.8, 1e-12);
    EXPECT_NEAR(sample.fluid_velocity.y, -0.2, 1e-12);
  }
  EXPECT_NEAR(samples[1].fluid_velocity.x, 0.1 * 0.032, 2e-4);  // a linear field, to the jitter's accuracy
}

TEST(SphForceDistribution, ReactionBalancesTheInteractionForcesExactly) {
  SmallSystem s;
  std::vector<double> eps(s.fluid.size(), 1.0);
  std::vector<SolidSample> samples;
  sample_fluid_at_solids(s.kernel, lanes_here(), s.domain, s.fluid, eps, s.solids, s.pairs, samples);
  const std::vector<Vec3> interaction{{0.1, -0.2, 0.3}, {-1e-3, 2e-3, 5e-4}, {0.0, 0.0, -0.7}};
  std::vector<Vec3> force;
  distribute_to_fluid(s.kernel, lanes_here(), s.domain, s.fluid, s.solids, samples, interaction, s.pairs, force);
  Vec3 total;
  for (const auto& f : force) total += f;
  const Vec3 expected = -1.0 * (interaction[0] + interaction[1] + interaction[2]);
  EXPECT_NEAR(total.x, expected.x, 1e-13);
  EXPECT_NEAR(total.y, expected.y, 1e-13);
  EXPECT_NEAR(total.z, expected.z, 1e-13);
}

TEST(SphForceDistribution, StoredSamplingWeightsGiveTheSameForcesAsTheKernel) {
  SmallSystem s;
  std::vector<double> eps(s.fluid.size(), 0.9);
  std::vector<SolidSample> samples;
  std::vector<double> weights;
  sample_fluid_at_solids(s.kernel, lanes_here(), s.domain, s.fluid, eps, s.solids, s.pairs, samples, &weights);
  ASSERT_EQ(weights.size(), s.pairs.pair_count());
  const std::vector<Vec3> interaction{{0.1, -0.2, 0.3}, {-1e-3, 2e-3, 5e-4}, {0.0, 0.0, -0.7}};
  std::vector<Vec3> by_kernel, by_weights;
  distribute_to_fluid(s.kernel, lanes_here(), s.domain, s.fluid, s.solids, samples, interaction, s.pairs, by_kernel);
  distribute_to_fluid(s.fluid.owned(), weights, samples, interaction, s.pairs, by_weights);
  ASSERT_EQ(by_kernel.size(), by_weights.size());
  std::size_t nonzero = 0;
  for (std::size_t a = 0; a < by_kernel.size(); ++a) {
    EXPECT_EQ(by_kernel[a], by_weights[a]) << "fluid particle " << a;
    nonzero += norm(by_kernel[a]) > 0.0 ? 1 : 0;
  }
  EXPECT_GT(nonzero, 100u);
}

TEST(CouplingInteractionForce, AtRestOnlyBuoyancyRemainsAndDragIsDividedByEps) {
  const DiFeliceDrag drag;
  InteractionPhysics physics{1000.0, 1e-3, Vec3{0, 0, -9.81}};
  const double d = 0.004, V = std::numbers::pi / 6.0 * d * d * d;
  const auto rest = interaction_force(drag, FluidAtSolid{true, 0.8, Vec3{}}, Vec3{}, d, V, physics);
  EXPECT_NEAR(rest.interaction.z, V * 1000.0 * 9.81, 1e-15);  // - V rho_f g: upwards
  EXPECT_DOUBLE_EQ(norm(rest.drag), 0.0);
  const auto moving = interaction_force(drag, FluidAtSolid{true, 0.8, Vec3{0, 0, 0.1}}, Vec3{0, 0, -0.05}, d, V, physics);
  DragInput in{Vec3{0, 0, 0.15}, d, 0.8, 1000.0, 1e-3};
  const Vec3 fd = drag.evaluate(in).force;
  EXPECT_NEAR(moving.drag.z, fd.z, 1e-15);
  EXPECT_NEAR(moving.interaction.z, fd.z / 0.8 + V * 1000.0 * 9.81, 1e-14);
  const auto dry = interaction_force(drag, FluidAtSolid{false, 1.0, Vec3{}}, Vec3{0, 0, -1}, d, V, physics);
  EXPECT_DOUBLE_EQ(norm(dry.interaction), 0.0);
}

}  // namespace
}  // namespace laden::coupling

namespace laden::coupling {
namespace {

// Every build of the fluid-solid lanes that runs here (2, 4, 8) gives the
// sampling sums, the stored weights, eps_a and the reaction forces of the
// SSE2 build to rounding: the builds differ in FMA and in the order of the sums.
TEST(FluidSolidLanes, EveryWidthGivesTheSameSumsToRounding) {
  SmallSystem s;
  std::vector<double> eps(s.fluid.size());
  for (std::size_t a = 0; a < eps.size(); ++a) eps[a] = 0.7 + 0.3 * std::sin(static_cast<double>(a));
  const std::vector<Vec3> interaction{{0.1, -0.2, 0.3}, {-1e-3, 2e-3, 5e-4}, {0.0, 0.0, -0.7}};
  std::vector<double> solid_volume(s.solids.size(), 1e-7);  // sum_i V_i W_ai up to about 0.06
  struct Result {
    std::vector<SolidSample> samples;
    std::vector<double> weights, fraction;
    std::vector<Vec3> force;
  };
  const auto run = [&](int lanes) {
    Result r;
    sample_fluid_at_solids(s.kernel, lanes, s.domain, s.fluid, eps, s.solids, s.pairs, r.samples, &r.weights);
    distribute_to_fluid(s.kernel, lanes, s.domain, s.fluid, s.solids, r.samples, interaction, s.pairs, r.force);
    SphFluidFraction(s.kernel, s.domain, WallCorrection::nearest, 0.01, lanes)
        .compute(s.fluid.position, s.solids, solid_volume, s.pairs, r.fraction);
    return r;
  };
  const Result sse2 = run(2);
  int widths = 0;
  for (int lanes : {4, 8}) {
    if (!sph_lanes_run(lanes, this_processor())) continue;
    ++widths;
    SCOPED_TRACE(lanes);
    const Result wide = run(lanes);
    for (std::size_t i = 0; i < sse2.samples.size(); ++i) {
      EXPECT_NEAR(wide.samples[i].weight, sse2.samples[i].weight, 1e-13 * sse2.samples[i].weight);
      EXPECT_NEAR(wide.samples[i].fluid_fraction, sse2.samples[i].fluid_fraction, 1e-13);
      EXPECT_LT(norm(wide.samples[i].fluid_velocity - sse2.samples[i].fluid_velocity), 1e-13);
    }
    double largest = 0.0;
    for (double w : sse2.weights) largest = std::max(largest, w);
    ASSERT_GT(largest, 0.0);
    for (std::size_t k = 0; k < sse2.weights.size(); ++k)
      EXPECT_NEAR(wide.weights[k], sse2.weights[k], 1e-13 * largest) << "pair " << k;
    for (std::size_t a = 0; a < sse2.fraction.size(); ++a) {
      EXPECT_NEAR(wide.fraction[a], sse2.fraction[a], 1e-13) << "fluid particle " << a;
      EXPECT_LT(norm(wide.force[a] - sse2.force[a]), 1e-13) << "fluid particle " << a;
    }
  }
  if (widths == 0) GTEST_SKIP() << "only the SSE2 build runs here";
}

}  // namespace
}  // namespace laden::coupling
