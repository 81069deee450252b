// Without damping a sphere bouncing on walls keeps its energy (kinetic +
// potential + spring) within 0.1% over 100 bounces, and halving the time step
// cuts the error about 4x (velocity Verlet is second order).
//
// Why two set-ups: the contact force has a kink at first touch, so the energy
// error a bounce leaves behind depends on where entry and exit fall inside a
// time step. Under gravity the contact lasts a non-integer number of steps and
// that phase jumps erratically with dt, so the error after many bounces is
// O(dt^2) only on average; its sequence over dt is not a clean power law.
// Without gravity entry and exit errors cancel, leaving the in-contact
// deviation of velocity Verlet, a clean O(dt^2): that run measures the order.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../unit/dem/dem_test_support.hpp"

namespace laden::dem {
namespace {

using namespace testing;

constexpr double r = 0.002, rho = 1200.0, kn = 2000.0;

double mass() { return rho * sphere_volume(r); }
ContactModel elastic() { return linear_model(kn, "none", 0.0, "frictionless", mass()); }

// Largest |E - E0| / E0 of a sphere flying between a floor and a ceiling, no gravity.
double between_two_walls(double steps_per_contact, int bounces) {
  const double height = 0.0113, u = 0.2, m = mass();
  const Domain domain = box({-0.005, -0.005, 0.0}, {0.005, 0.005, height}, "zlo zhi");
  ParticleStore p;
  p.add(sphere({0.0, 0.0, 0.005}, {0.0, 0.0, -u}, r, rho));
  DemSolver solver(domain, elastic(), settings(elastic().contact_time() / steps_per_contact, {}, 0.1 * r), p);
  const auto& q = solver.particles();
  auto energy = [&] {
    const double z = q.position[0].z;
    const double overlap = std::max(0.0, r - z) + std::max(0.0, z + r - height);
    return 0.5 * m * norm2(q.velocity[0]) + 0.5 * kn * overlap * overlap;
  };
  const double e0 = energy();
  double worst = 0.0;
  bool touching = false;
  for (int count = 0; count < bounces;) {
    solver.step();
    worst = std::max(worst, std::fabs(energy() - e0) / e0);
    const double z = q.position[0].z;
    const bool now = z < r || z > height - r;
    if (touching && !now) ++count;
    touching = now;
  }
  return worst;
}

// Largest |E - E0| / E0 over 100 bounces on the floor under gravity, for
// several drop heights; E is measured from the height of first touch.
double on_the_floor(double steps_per_contact, int bounces, int heights) {
  const double g = 9.81, m = mass();
  double worst = 0.0;
  for (int k = 0; k < heights; ++k) {
    const double h = 0.001 + 0.001 * k / heights;
    const Domain domain = box({-0.005, -0.005, 0.0}, {0.005, 0.005, 0.05}, "zlo");
    ParticleStore p;
    p.add(sphere({0.0, 0.0, r + h}, {}, r, rho));
    DemSolver solver(domain, elastic(), settings(elastic().contact_time() / steps_per_contact, {0.0, 0.0, -g}, 0.1 * r),
                     p);
    const auto& q = solver.particles();
    auto energy = [&] {
      const double z = q.position[0].z;
      const double overlap = std::max(0.0, r - z);
      return 0.5 * m * norm2(q.velocity[0]) + m * g * (z - r) + 0.5 * kn * overlap * overlap;
    };
    const double e0 = energy();
    bool touching = false;
    for (int count = 0; count < bounces;) {
      solver.step();
      worst = std::max(worst, std::fabs(energy() - e0) / e0);
      const bool now = q.position[0].z < r;
      if (touching && !now) ++count;
      touching = now;
    }
  }
  return worst;
}

TEST(DemEnergy, ElasticBouncesConserveEnergyToSecondOrder) {
  const double coarse = between_two_walls(100.0, 100);
  const double fine = between_two_walls(200.0, 100);
  const double ratio = coarse / fine;
  std::printf("100 wall contacts, no gravity: max energy error %.3e (dt = t_c/100), %.3e (t_c/200), ratio %.3f\n",
              coarse, fine, ratio);
  EXPECT_LT(coarse, 1e-3);
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.5);
}

TEST(DemEnergy, HundredBouncesOnTheFloorKeepEnergyWithinATenthOfAPercent) {
  const double worst = on_the_floor(200.0, 100, 6);
  std::printf("100 bounces on the floor under gravity, 6 drop heights, dt = t_c/200: max energy error %.3e\n", worst);
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace laden::dem
