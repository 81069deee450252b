// delta-SPH density diffusion in the superficial-density form (pair_terms.hpp):
// it diffuses the physical density rho_bar/eps, weighted by the pair's mean
// fluid fraction, so a fluid at rest whose superficial density follows eps
// (eq:state: p uniform) sees no diffusion, while a physical-density
// disturbance is diffused and the term stays antisymmetric.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph_test_box.hpp"
#include "wcsph_solver.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

constexpr double pi = 3.14159265358979323846;

using test::periodic_box_2d;

WcsphParameters parameters(double dx, double delta) {
  WcsphParameters p;
  p.rates.eos = {1000.0, 10.0, 7.0, 0.0};
  p.rates.kinematic_viscosity = 1e-3;
  p.rates.density_diffusion = delta;
  p.spacing = dx;
  p.neighbour_skin = 0.2 * 1.5 * dx;
  return p;
}

// A lattice at rest with eps varying along x (0.6 to 1) and rho_bar = eps rho0 (1 + disturbance).
FluidParticles porous_fluid(int n, double dx, double disturbance, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  FluidParticles p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec3 x{(i + 0.5) * dx, (j + 0.5) * dx, 0.0};
      const double eps = 0.8 + 0.2 * std::cos(2.0 * pi * x.x / (n * dx));
      const double rho = eps * 1000.0 * (1.0 + disturbance * jitter(rng));
      p.add(x, Vec3{}, rho, rho * dx * dx);
      p.fluid_fraction.back() = eps;
    }
  return p;
}

}  // namespace

TEST(DensityDiffusion, VanishesAtRestWhenTheSuperficialDensityFollowsTheFluidFraction) {
  const double dx = 0.01;
  const int n = 20;
  WcsphSolver solver(parameters(dx, 0.1), make_kernel("wendland_c2", 1.5 * dx, 2), periodic_box_2d(n * dx), {},
                     porous_fluid(n, dx, 0.0, 1));
  solver.initialize();
  // The scale of the term: one pair's diffusion of a 1% density step.
  const double scale = 2.0 * 0.1 * 1.5 * dx * 10.0 * 0.01 * 1000.0 / (dx * dx);
  for (double rate : solver.particles().density_rate) EXPECT_NEAR(rate, 0.0, 1e-9 * scale);
}

TEST(DensityDiffusion, MatchesTheBruteForceSumAndIsAntisymmetric) {
  const double dx = 0.01, delta = 0.1, c = 10.0;
  const int n = 16;
  const Domain domain = periodic_box_2d(n * dx);
  const Kernel kernel = make_kernel("wendland_c2", 1.5 * dx, 2);
  WcsphSolver without(parameters(dx, 0.0), kernel, domain, {}, porous_fluid(n, dx, 0.01, 5));
  WcsphSolver with(parameters(dx, delta), kernel, domain, {}, porous_fluid(n, dx, 0.01, 5));
  without.initialize();
  with.initialize();
  const auto& p = with.particles();
  const auto& k = std::get<WendlandC2>(kernel);
  double conserved = 0.0, magnitude = 0.0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    double expected = 0.0;
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (b == a) continue;
      const Vec3 d = domain.minimum_image(p.position[a] - p.position[b]);
      const double r = norm(d);
      if (r >= k.support()) continue;
      const double eps_ab = 0.5 * (p.fluid_fraction[a] + p.fluid_fraction[b]);
      const double psi = p.density[a] / p.fluid_fraction[a] - p.density[b] / p.fluid_fraction[b];
      expected += 2.0 * delta * k.h * c * eps_ab * p.mass[b] / p.density[b] * psi * k.gradient_over_r(r);
    }
    const double diffusion = p.density_rate[a] - without.particles().density_rate[a];
    EXPECT_NEAR(diffusion, expected, 1e-9 * std::abs(expected) + 1e-6);
    conserved += p.mass[a] / p.density[a] * diffusion;
    magnitude += std::abs(p.mass[a] / p.density[a] * diffusion);
  }
  EXPECT_GT(magnitude, 0.0);
  EXPECT_NEAR(conserved, 0.0, 1e-12 * magnitude);
}

TEST(DensityDiffusion, DampsAPhysicalDensityDisturbanceInAPorousRegion) {
  const double dx = 0.01;
  const int n = 16;
  const Domain domain = periodic_box_2d(n * dx);
  const Kernel kernel = make_kernel("wendland_c2", 1.5 * dx, 2);
  const auto spread = [&](double delta) {
    WcsphSolver solver(parameters(dx, delta), kernel, domain, {}, porous_fluid(n, dx, 0.01, 9));
    solver.initialize();
    for (int s = 0; s < 100; ++s) solver.advance(0.5 * solver.stable_time_step());
    double sum2 = 0.0;
    const auto& p = solver.particles();
    for (std::size_t a = 0; a < p.size(); ++a) sum2 += std::pow(p.density[a] / (p.fluid_fraction[a] * 1000.0) - 1.0, 2);
    return std::sqrt(sum2 / p.size());
  };
  EXPECT_LT(spread(0.1), 0.5 * spread(0.0));
}
