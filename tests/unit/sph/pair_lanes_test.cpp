// The builds of the fluid pair loop (pair_lanes.hpp), two SSE2 lanes, four
// AVX2 lanes and eight AVX-512 lanes, give the same rates up to rounding: a jittered 3D lattice
// with random velocities and densities, periodic along x and y, a ghost wall
// below (so the wall-gradient sums run), delta-SPH and artificial viscosity
// on, for every kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "pair_lanes.hpp"
#include "vector_units.hpp"
#include "wcsph_solver.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

constexpr double rho0 = 1000.0, c = 20.0, dx = 0.01;
constexpr int n = 11;

Domain column() {
  Domain d;
  d.dimension = 3;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{n * dx, n * dx, 2.0 * n * dx};
  d.periodic = {true, true, false};
  WallPlane floor;
  floor.name = "zlo";
  floor.point = d.lo;
  floor.normal = Vec3{0, 0, 1};
  d.walls.push_back(floor);
  return d;
}

FluidParticles jittered_fluid(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FluidParticles p;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x{(i + 0.5 + 0.1 * u(rng)) * dx, (j + 0.5 + 0.1 * u(rng)) * dx, (k + 0.5 + 0.1 * u(rng)) * dx};
        p.add(x, 0.05 * Vec3{u(rng), u(rng), u(rng)}, rho0 * (1.0 + 0.01 * u(rng)), rho0 * dx * dx * dx);
        p.fluid_fraction.back() = 0.9 + 0.1 * u(rng);
        p.density.back() *= p.fluid_fraction.back();
      }
  return p;
}

// The jittered column with every pair term on, in the build of `lanes` lanes.
WcsphSolver column_solver(int lanes, const std::string& kernel_name) {
  WcsphParameters parameters;
  parameters.rates.eos = {rho0, c, 7.0, 0.0};
  parameters.rates.kinematic_viscosity = 1e-3;
  parameters.rates.gravity = Vec3{0, 0, -9.81};
  parameters.rates.density_diffusion = 0.1;
  parameters.rates.artificial_viscosity = 0.05;
  parameters.rates.wall_min_distance = 0.25 * dx;
  parameters.rates.lanes = lanes;
  parameters.spacing = dx;
  parameters.neighbour_skin = 0.2 * 1.5 * dx;
  const Domain domain = column();
  return WcsphSolver(parameters, make_kernel(kernel_name, 1.5 * dx, 3), domain, walls_from_domain(domain),
                     jittered_fluid(11));
}

FluidParticles rates_with(int lanes, const std::string& kernel_name) {
  WcsphSolver solver = column_solver(lanes, kernel_name);
  solver.initialize();
  return solver.particles();
}

}  // namespace

TEST(PairLanes, SseAvx2AndAvx512BuildsGiveTheSameRates) {
  if (!sph_lanes_run(4, this_processor())) GTEST_SKIP() << "no AVX2 + FMA here";
  for (const std::string kernel : {"cubic_spline", "quintic_spline", "wendland_c2"}) {
    SCOPED_TRACE(kernel);
    const bool wide = sph_lanes_run(8, this_processor());  // else the AVX-512 build does not run here
    const FluidParticles sse = rates_with(2, kernel), avx = rates_with(4, kernel);
    const FluidParticles avx512 = wide ? rates_with(8, kernel) : avx;
    double acceleration_scale = 0.0, density_scale = 0.0;
    for (std::size_t a = 0; a < sse.size(); ++a) {
      acceleration_scale = std::max(acceleration_scale, norm(sse.acceleration[a]));
      density_scale = std::max(density_scale, std::abs(sse.density_rate[a]));
    }
    ASSERT_GT(acceleration_scale, 1.0);
    ASSERT_GT(density_scale, 1.0);
    for (std::size_t a = 0; a < sse.size(); ++a) {
      EXPECT_LT(norm(sse.acceleration[a] - avx.acceleration[a]), 1e-12 * acceleration_scale) << "particle " << a;
      EXPECT_NEAR(sse.density_rate[a], avx.density_rate[a], 1e-12 * density_scale) << "particle " << a;
      if (!wide) continue;
      EXPECT_LT(norm(sse.acceleration[a] - avx512.acceleration[a]), 1e-12 * acceleration_scale) << "particle " << a;
      EXPECT_NEAR(sse.density_rate[a], avx512.density_rate[a], 1e-12 * density_scale) << "particle " << a;
    }
  }
}

namespace {

// The state after `steps` steps of the jittered column in the build of `lanes` lanes.
FluidParticles run_with(int lanes, int steps) {
  WcsphSolver solver = column_solver(lanes, "cubic_spline");
  solver.initialize();
  for (int s = 0; s < steps; ++s) solver.advance(solver.stable_time_step());
  return solver.particles();
}

}  // namespace

// case.simd changes the bits, not the physics: after 20 steps every pair of
// widths that runs here agrees on densities and velocities to rounding.
TEST(PairLanes, ShortRunsOfEveryWidthAgreeToRounding) {
  std::vector<int> widths;
  for (int lanes : {2, 4, 8})
    if (sph_lanes_run(lanes, this_processor())) widths.push_back(lanes);
  if (widths.size() < 2) GTEST_SKIP() << "only one build runs here";
  std::vector<FluidParticles> states;
  for (int lanes : widths) states.push_back(run_with(lanes, 20));
  double speed_scale = 0.0;
  for (const auto& v : states[0].velocity) speed_scale = std::max(speed_scale, norm(v));
  ASSERT_GT(speed_scale, 0.01);
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t j = i + 1; j < states.size(); ++j) {
      SCOPED_TRACE(std::to_string(widths[i]) + " and " + std::to_string(widths[j]) + " lanes");
      const FluidParticles &a = states[i], &b = states[j];
      ASSERT_EQ(a.size(), b.size());
      bool some_bits_differ = false;
      for (std::size_t p = 0; p < a.size(); ++p) {
        EXPECT_NEAR(a.density[p], b.density[p], 1e-10 * a.density[p]) << "particle " << p;
        EXPECT_LT(norm(a.velocity[p] - b.velocity[p]), 1e-9 * speed_scale) << "particle " << p;
        EXPECT_LT(norm(a.position[p] - b.position[p]), 1e-12 * dx) << "particle " << p;
        some_bits_differ = some_bits_differ || a.density[p] != b.density[p] || !(a.velocity[p] == b.velocity[p]);
      }
      EXPECT_TRUE(some_bits_differ) << "the builds should differ in rounding (else the test compares one build)";
    }
}
