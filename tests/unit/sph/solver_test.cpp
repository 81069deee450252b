#include <gtest/gtest.h>

#include <omp.h>

#include <random>

#include "sph_test_box.hpp"
#include "wcsph_solver.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

using test::periodic_box_2d;

WcsphParameters parameters(double dx, double c) {
  WcsphParameters p;
  p.rates.eos = {1000.0, c, 7.0, 0.0};
  p.rates.kinematic_viscosity = 1e-3;
  p.spacing = dx;
  p.neighbour_skin = 0.2 * 1.2 * dx;
  return p;
}

FluidParticles disordered_fluid(int n, double dx, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  FluidParticles p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec3 x{(i + 0.5 + jitter(rng)) * dx, (j + 0.5 + jitter(rng)) * dx, 0.0};
      const double rho = 1000.0 * (1.0 + 0.01 * jitter(rng));
      p.add(x, Vec3{jitter(rng), jitter(rng), 0.0}, rho, 1000.0 * dx * dx);
    }
  return p;
}

}  // namespace

TEST(WcsphSolver, PairLoopMatchesBruteForceSums) {
  const double dx = 0.01;
  const int n = 16;
  const Domain domain = periodic_box_2d(n * dx);
  const Kernel kernel = make_kernel("cubic_spline", 1.2 * dx, 2);
  WcsphSolver solver(parameters(dx, 10.0), kernel, domain, {}, disordered_fluid(n, dx, 7));
  solver.initialize();
  const auto& p = solver.particles();
  const auto& k = std::get<CubicSpline>(kernel);
  const double nu = 1e-3, delta2 = 0.01 * k.h * k.h;
  for (std::size_t a = 0; a < p.size(); a += 37) {
    double drho = 0.0;
    Vec3 acc;
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (b == a) continue;
      const Vec3 d = domain.minimum_image(p.position[a] - p.position[b]);
      const double r = norm(d);
      if (r >= k.support()) continue;
      const Vec3 grad = k.gradient_over_r(r) * d;
      const Vec3 u = p.velocity[a] - p.velocity[b];
      drho += p.mass[b] * dot(u, grad);  // eq:continuity-SPH
      const double ra = p.density[a], rb = p.density[b];
      acc -= p.mass[b] * (p.pressure[a] / (ra * ra) + p.pressure[b] / (rb * rb)) * grad;  // eq:momentum-SPH
      acc += p.mass[b] * nu * (ra + rb) / (ra * rb) * dot(d, grad) / (r * r + delta2) * u;
    }
    EXPECT_NEAR(p.density_rate[a], drho, 1e-9 * std::abs(drho) + 1e-9);
    EXPECT_NEAR(p.acceleration[a].x, acc.x, 1e-9 * norm(acc));
    EXPECT_NEAR(p.acceleration[a].y, acc.y, 1e-9 * norm(acc));
  }
}

TEST(WcsphSolver, ConservesMomentumWithoutWalls) {
  const double dx = 0.01;
  const int n = 16;
  WcsphSolver solver(parameters(dx, 10.0), make_kernel("quintic_spline", 1.2 * dx, 2), periodic_box_2d(n * dx), {},
                     disordered_fluid(n, dx, 3));
  solver.initialize();
  const auto momentum = [&] {
    Vec3 m;
    for (std::size_t a = 0; a < solver.particles().size(); ++a)
      m += solver.particles().mass[a] * solver.particles().velocity[a];
    return m;
  };
  const Vec3 before = momentum();
  for (int s = 0; s < 50; ++s) solver.advance(0.5 * solver.stable_time_step());
  const Vec3 after = momentum();
  EXPECT_NEAR(after.x, before.x, 1e-12);
  EXPECT_NEAR(after.y, before.y, 1e-12);
}

TEST(WcsphSolver, DeterministicForAGivenThreadCount) {
  const double dx = 0.01;
  const int n = 20;
  const auto run = [&](int threads) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    WcsphSolver solver(parameters(dx, 10.0), make_kernel("wendland_c2", 1.3 * dx, 2), periodic_box_2d(n * dx), {},
                       disordered_fluid(n, dx, 11));
    solver.initialize();
    for (int s = 0; s < 40; ++s) solver.advance(0.5 * solver.stable_time_step());
    omp_set_num_threads(saved);
    return solver.particles().position;
  };
  const auto two_a = run(2), two_b = run(2), one = run(1);
  EXPECT_EQ(two_a, two_b);
  for (std::size_t a = 0; a < one.size(); ++a) EXPECT_NEAR(one[a].x, two_a[a].x, 1e-9);
}

TEST(WcsphSolver, HydrostaticColumnOnAFloorIsInEquilibrium) {
  // 2D column, periodic in x, floor at y = 0, free surface, initial density
  // from rho0 g depth: the ghosts must hold the bottom layers at rest.
  const double dx = 0.005, h = 1.5 * dx, g = 9.81, c = 20.0;
  const int nx = 12, ny = 20;
  Domain domain;
  domain.dimension = 2;
  domain.lo = Vec3{0, 0, 0};
  domain.hi = Vec3{nx * dx, 2 * ny * dx, 0};
  domain.periodic = {true, false, false};
  WallPlane floor;
  floor.name = "ylo";
  floor.point = Vec3{};
  floor.normal = Vec3{0, 1, 0};
  domain.walls = {floor};
  WcsphParameters par = parameters(dx, c);
  par.rates.gravity = Vec3{0, -g, 0};
  par.rates.kinematic_viscosity = 1e-6;
  FluidParticles p;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double depth = ny * dx - (j + 0.5) * dx;
      const double rho = par.rates.eos.density_at(1000.0 * g * depth);
      p.add(Vec3{(i + 0.5) * dx, (j + 0.5) * dx, 0}, Vec3{}, rho, rho * dx * dx);
    }
  WcsphSolver solver(par, make_kernel("wendland_c2", h, 2), domain, walls_from_domain(domain), p);
  solver.initialize();
  // The residual of a lattice in the bulk (its second moment is not exactly
  // the identity at h/dx = 1.5) bounds what the wall may add.
  double bulk = 0.0, floor_layers = 0.0;
  for (std::size_t a = 0; a < solver.particles().size(); ++a) {
    const double y = solver.particles().position[a].y;
    const double acc = norm(solver.particles().acceleration[a]);
    if (y > ny * dx - 2 * h) continue;  // truncated support at the surface
    EXPECT_LT(acc, 0.01 * g) << "y = " << y;
    (y < 2 * h ? floor_layers : bulk) = std::max(y < 2 * h ? floor_layers : bulk, acc);
  }
  EXPECT_LT(floor_layers, 1.5 * bulk + 1e-6 * g);
}
