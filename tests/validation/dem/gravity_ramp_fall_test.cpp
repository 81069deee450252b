// Free fall under the ramped gravity of eq:f_g_damping / eq:t_damp matches
// the integrated xi(t): v = g [rho_amb t + (rho_s - rho_amb) int xi] / rho_s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../unit/dem/dem_test_support.hpp"
#include "gravity_ramp.hpp"

namespace laden::dem {
namespace {

using namespace testing;

void check_fall(double rho_amb) {
  const double r = 0.002, rho = 1200.0, g = -9.81, t_damp = 0.1, z0 = 0.9;
  const double m = rho * sphere_volume(r);
  const ContactModel model = linear_model(2000.0, "restitution", 0.5, "linear_coulomb", m);
  const Domain domain = box({-0.01, -0.01, 0.0}, {0.01, 0.01, 1.0}, "zlo");
  ParticleStore p;
  p.add(sphere({0.0, 0.0, z0}, {}, r, rho));
  SolverSettings st = settings(1e-5, {0.0, 0.0, g}, 0.1 * r);
  st.t_damp = t_damp;
  st.ambient_density = rho_amb;
  DemSolver solver(domain, model, st, p);
  const double a = rho_amb / rho;  // share of gravity present from the start
  double worst_v = 0.0, worst_z = 0.0;
  for (double t_end : {0.025, 0.05, 0.1, 0.15, 0.2}) {
    solver.advance(t_end - solver.time());
    const double t = solver.time();
    const double v = g * (a * t + (1.0 - a) * gravity_ramp_integral(t, t_damp));
    const double z = z0 + g * (a * 0.5 * t * t + (1.0 - a) * gravity_ramp_double_integral(t, t_damp));
    const auto& q = solver.particles();
    worst_v = std::max(worst_v, std::fabs(q.velocity[0].z - v) / std::fabs(v));
    worst_z = std::max(worst_z, std::fabs(q.position[0].z - z) / std::fabs(z - z0));
    EXPECT_NEAR(solver.gravity_factor(), gravity_ramp(t, t_damp), 1e-15);
  }
  std::printf("ramped fall (rho_amb = %g): worst relative error velocity %.2e, drop %.2e\n", rho_amb, worst_v,
              worst_z);
  EXPECT_LT(worst_v, 1e-6);
  EXPECT_LT(worst_z, 1e-6);
}

TEST(DemGravityRamp, FreeFallMatchesIntegratedRamp) { check_fall(0.0); }
TEST(DemGravityRamp, FreeFallWithAmbientDensity) { check_fall(1000.0); }

}  // namespace
}  // namespace laden::dem
