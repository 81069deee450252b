// A sphere thrown without spin onto a frictional plane slides, decelerating at
// mu g, until its contact point stops slipping; it then rolls at 5/7 of its
// initial speed (angular momentum about the contact point is conserved), at
// t = 2 v0 / (7 mu g). Both within 1%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../unit/dem/dem_test_support.hpp"

namespace laden::dem {
namespace {

using namespace testing;

TEST(DemRolling, SlidingSphereRollsAtFiveSevenths) {
  const double r = 0.002, rho = 1200.0, kn = 2000.0, mu = 0.3, g = 9.81, v0 = 0.1;
  const double m = rho * sphere_volume(r);
  const ContactModel model = linear_model(kn, "restitution", 0.5, "linear_coulomb", m);
  const Domain domain = box({-0.01, -0.05, 0.0}, {0.2, 0.05, 0.05}, "zlo", "", mu);
  ParticleStore p;
  // Resting at its equilibrium overlap m g / kn, moving along +x without spin.
  p.add(sphere({0.0, 0.0, r - m * g / kn}, {v0, 0.0, 0.0}, r, rho));
  SolverSettings st = settings(model.contact_time() / 100.0, {0.0, 0.0, -g}, 0.1 * r);
  st.wall_friction = mu;
  DemSolver solver(domain, model, st, p);

  auto slip = [&] {
    const auto& q = solver.particles();
    return q.velocity[0].x - r * q.angular_velocity[0].y;  // contact-point speed
  };
  double s_prev = slip(), v_prev = solver.particles().velocity[0].x, t_prev = 0.0;
  double v_roll = -1.0, t_roll = -1.0;
  while (solver.time() < 0.1) {
    solver.step();
    const double s = slip(), v = solver.particles().velocity[0].x;
    if (s <= 0.0) {
      const double f = s_prev / (s_prev - s);  // interpolate to zero slip
      v_roll = v_prev + f * (v - v_prev);
      t_roll = t_prev + f * (solver.time() - t_prev);
      break;
    }
    s_prev = s;
    v_prev = v;
    t_prev = solver.time();
  }
  ASSERT_GT(t_roll, 0.0) << "the sphere never started rolling";
  const double speed_error = std::fabs(v_roll / (5.0 / 7.0 * v0) - 1.0);
  const double time_error = std::fabs(t_roll / (2.0 * v0 / (7.0 * mu * g)) - 1.0);
  std::printf("rolling starts at t = %.6e s with v = %.6e m/s: 5/7 error %.2e, time error %.2e\n", t_roll, v_roll,
              speed_error, time_error);
  EXPECT_LT(speed_error, 0.01);
  EXPECT_LT(time_error, 0.01);
}

}  // namespace
}  // namespace laden::dem
