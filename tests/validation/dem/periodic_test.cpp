// Periodic boundaries: a sphere crossing a periodic face re-enters on the
// other side at the right place, and spheres touch across the face.
#include <gtest/gtest.h>

#include <cmath>

#include "../../unit/dem/dem_test_support.hpp"

namespace laden::dem {
namespace {

using namespace testing;

constexpr double r = 0.002, rho = 1200.0;

ContactModel model() { return linear_model(2000.0, "restitution", 0.5, "linear_coulomb", 0.5 * rho * sphere_volume(r)); }

TEST(DemPeriodic, SphereCrossingAFaceWraps) {
  const Domain domain = box({0.0, 0.0, 0.0}, {0.05, 0.04, 0.04}, "", "xyz");
  ParticleStore p;
  const Vec3 v{0.5, -0.3, 0.2};
  const Vec3 x0{0.049, 0.001, 0.039};
  p.add(sphere(x0, v, r, rho));
  DemSolver solver(domain, model(), settings(1e-5), p);
  for (int k = 0; k < 1000; ++k) solver.step();
  const double t = solver.time();
  const Vec3 x = solver.particles().position[0];
  // Unwrapped: x0 + v t; each axis crossed its face once.
  const Vec3 expected{x0.x + v.x * t - 0.05, x0.y + v.y * t + 0.04, x0.z + v.z * t - 0.04};
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(x[a], expected[a], 1e-12) << "axis " << a;
    EXPECT_GE(x[a], domain.lo[a]);
    EXPECT_LT(x[a], domain.hi[a]);
  }
  EXPECT_EQ(solver.particles().velocity[0], v);
}

TEST(DemPeriodic, SpheresCollideAcrossTheFace) {
  const Domain domain = box({0.0, 0.0, 0.0}, {0.05, 0.04, 0.04}, "", "x");
  ParticleStore p;
  // Sphere 0 just inside lo moving -x, sphere 1 just inside hi moving +x: they meet across x = 0.
  p.add(sphere({0.0025, 0.02, 0.02}, {-0.1, 0.0, 0.0}, r, rho));
  p.add(sphere({0.0475, 0.02, 0.02}, {0.1, 0.0, 0.0}, r, rho));
  DemSolver solver(domain, model(), settings(1e-6, {}, 0.1 * r), p);
  bool touched = false;
  for (int k = 0; k < 20000; ++k) {
    solver.step();
    touched = touched || solver.contact_counts().pairs > 0;
    const auto& q = solver.particles();
    EXPECT_NEAR(q.velocity[0].x + q.velocity[1].x, 0.0, 1e-15);  // momentum conserved
  }
  EXPECT_TRUE(touched);
  const auto& q = solver.particles();
  const std::size_t a = q.index_of(0), b = q.index_of(1);
  EXPECT_GT(q.velocity[a].x, 0.0);  // bounced back
  EXPECT_LT(q.velocity[b].x, 0.0);
  EXPECT_NEAR(q.velocity[a].x, 0.05, 0.005);  // e = 0.5
}

}  // namespace
}  // namespace laden::dem
