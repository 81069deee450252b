// The loads the spheres put on the walls (wall_loads.hpp), against forces
// worked out by hand: a sphere sliding on the floor with no spin presses it
// with its weight m g and drags it forward with the Coulomb force mu m g
// (the wall's force on the sphere reversed); a wall it does not touch carries
// nothing.
#include <gtest/gtest.h>

#include <numbers>

#include "dem_test_support.hpp"

namespace laden::dem {
namespace {

using namespace testing;

TEST(WallLoads, SlidingSpherePressesAndDragsTheFloor) {
  const double r = 0.001, rho = 2500.0, g = 9.81, kn = 100.0, mu = 0.5, v = 0.1;
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const ContactModel model = linear_model(kn, "restitution", 0.3, "linear_coulomb", m);
  const Domain domain = box({0, 0, 0}, {0.02, 0.02, 0.02}, "zlo xhi", "", mu);
  ParticleStore p;
  // At the overlap where kn delta = m g, moving along x without spin.
  p.add(sphere({0.005, 0.01, r - m * g / kn}, {v, 0.0, 0.0}, r, rho));
  DemSolver solver(domain, model, settings(1e-5, {0.0, 0.0, -g}, 0.1 * r), p);
  // The tangential spring reaches the Coulomb limit within a few steps
  // (kt = 2/7 kn: |F_t| = kt v t = mu m g at t = 0.6 ms); the sphere slides
  // until v = 5/7 of its start, 2 v / (7 mu g) = 5.8 ms.
  for (int k = 0; k < 200; ++k) solver.step();
  const WallLoads loads = solver.wall_loads();
  ASSERT_EQ(loads.force.size(), 2u);  // in the order of domain.walls: xhi, zlo
  ASSERT_EQ(domain.walls[1].name, "zlo");
  EXPECT_EQ(loads.contacts[1], 1u);
  EXPECT_EQ(loads.contacts[0], 0u);
  EXPECT_NEAR(loads.force[1].z, -m * g, 1e-3 * m * g);      // pressed down by the weight
  EXPECT_NEAR(loads.force[1].x, mu * m * g, 1e-3 * m * g);  // dragged along the motion
  EXPECT_NEAR(loads.force[1].y, 0.0, 1e-12 * m * g);
  EXPECT_EQ(loads.force[0], Vec3{});
}

}  // namespace
}  // namespace laden::dem
