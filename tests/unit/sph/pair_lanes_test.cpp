// The builds of the fluid pair loop (pair_lanes.hpp), two SSE2 lanes, four
// AVX2 lanes and eight AVX-512 lanes, give the same rates up to rounding: a jittered 3D lattice
// with random velocities and densities, periodic along x and y, a ghost wall
// below (so the wall-gradient sums run), delta-SPH and artificial viscosity
// on, for every kernel.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "pair_lanes.hpp"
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

FluidParticles rates_with(int lanes, const std::string& kernel_name) {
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
  WcsphSolver solver(parameters, make_kernel(kernel_name, 1.5 * dx, 3), domain, walls_from_domain(domain),
                     jittered_fluid(11));
  solver.initialize();
  return solver.particles();
}

}  // namespace

TEST(PairLanes, SseAvx2AndAvx512BuildsGiveTheSameRates) {
  if (!(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))) GTEST_SKIP() << "no AVX2 + FMA here";
  for (const std::string kernel : {"cubic_spline", "quintic_spline", "wendland_c2"}) {
    SCOPED_TRACE(kernel);
    const bool wide = lane_width(8) == 8;  // else the AVX-512 build is not run here (rates_with(8) gives 4)
    const FluidParticles sse = rates_with(2, kernel), avx = rates_with(4, kernel), avx512 = rates_with(8, kernel);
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
