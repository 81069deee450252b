// Monaghan's artificial viscosity (pair_terms.hpp): Pi_ab acts only on pairs
// that approach each other, is antisymmetric (momentum is kept), matches the
// pair sum written out, does nothing to a uniform translation, and takes
// kinetic energy out of a fluid that is being compressed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sph_test_box.hpp"
#include "wcsph_solver.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

using test::periodic_box_2d;

constexpr double rho0 = 1000.0, c = 10.0;

WcsphParameters parameters(double dx, double alpha) {
  WcsphParameters p;
  p.rates.eos = {rho0, c, 7.0, 0.0};
  p.rates.kinematic_viscosity = 0.0;
  p.rates.artificial_viscosity = alpha;
  p.spacing = dx;
  p.neighbour_skin = 0.2 * 1.5 * dx;
  return p;
}

// A lattice at rho0 (so p = 0: only the viscous terms act) with random velocities plus a drift.
FluidParticles moving_fluid(int n, double dx, const Vec3& drift, double random_speed, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FluidParticles p;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      p.add(Vec3{(i + 0.5) * dx, (j + 0.5) * dx, 0.0}, drift + random_speed * Vec3{u(rng), u(rng), 0.0}, rho0,
            rho0 * dx * dx);
  return p;
}

}  // namespace

TEST(ArtificialViscosity, MatchesThePairSumAndKeepsMomentum) {
  const double dx = 0.01, alpha = 0.1;
  const int n = 16;
  const Domain domain = periodic_box_2d(n * dx);
  const Kernel kernel = make_kernel("wendland_c2", 1.5 * dx, 2);
  WcsphSolver solver(parameters(dx, alpha), kernel, domain, {}, moving_fluid(n, dx, Vec3{}, 0.1, 3));
  solver.initialize();
  const auto& p = solver.particles();
  const auto& k = std::get<WendlandC2>(kernel);
  Vec3 momentum;
  double magnitude = 0.0;
  for (std::size_t a = 0; a < p.size(); ++a) {
    Vec3 expected;
    for (std::size_t b = 0; b < p.size(); ++b) {
      if (b == a) continue;
      const Vec3 d = domain.minimum_image(p.position[a] - p.position[b]);
      const double r = norm(d);
      const double u_dot_d = dot(p.velocity[a] - p.velocity[b], d);
      if (r >= k.support() || u_dot_d >= 0.0) continue;
      const double mu = u_dot_d / (r * r + 0.01 * k.h * k.h);
      const double Pi = -alpha * c * k.h * mu / (0.5 * (p.density[a] + p.density[b]));
      expected -= p.mass[b] * Pi * k.gradient_over_r(r) * d;
    }
    for (int axis = 0; axis < 2; ++axis)
      EXPECT_NEAR(p.acceleration[a][axis], expected[axis], 1e-9 * norm(expected) + 1e-12);
    momentum += p.mass[a] * p.acceleration[a];
    magnitude += p.mass[a] * norm(p.acceleration[a]);
  }
  EXPECT_GT(magnitude, 0.0);
  EXPECT_LT(norm(momentum), 1e-12 * magnitude);
}

TEST(ArtificialViscosity, LeavesAUniformTranslationAlone) {
  const double dx = 0.01;
  const int n = 12;
  WcsphSolver solver(parameters(dx, 1.0), make_kernel("wendland_c2", 1.5 * dx, 2), periodic_box_2d(n * dx), {},
                     moving_fluid(n, dx, Vec3{0.3, -0.2, 0.0}, 0.0, 1));
  solver.initialize();
  for (const Vec3& a : solver.particles().acceleration) EXPECT_LT(norm(a), 1e-12);
}

TEST(ArtificialViscosity, DissipatesKineticEnergy) {
  const double dx = 0.01;
  const int n = 16;
  const Domain domain = periodic_box_2d(n * dx);
  const Kernel kernel = make_kernel("wendland_c2", 1.5 * dx, 2);
  // The kinetic energy taken out in the first evaluation: sum m_a u_a . a_a, only the viscosity acting.
  const auto power = [&](double alpha) {
    WcsphSolver solver(parameters(dx, alpha), kernel, domain, {}, moving_fluid(n, dx, Vec3{}, 0.1, 7));
    solver.initialize();
    const auto& p = solver.particles();
    double sum = 0.0;
    for (std::size_t a = 0; a < p.size(); ++a) sum += p.mass[a] * dot(p.velocity[a], p.acceleration[a]);
    return sum;
  };
  EXPECT_EQ(power(0.0), 0.0);
  EXPECT_LT(power(0.1), 0.0);
  // Linear in alpha: the term is alpha times a fixed pair sum.
  EXPECT_NEAR(power(0.2), 2.0 * power(0.1), 1e-9 * std::abs(power(0.1)));
}
