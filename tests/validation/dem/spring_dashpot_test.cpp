// Linear spring-dashpot against its analytic solution: a head-on collision
// lasts t_c = pi / sqrt(omega0^2 - beta^2) and leaves the relative speed
// scaled by e = exp(-beta t_c); both within 1%.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../../unit/dem/dem_test_support.hpp"

namespace laden::dem {
namespace {

using namespace testing;

struct Collision {
  double duration = 0.0;
  double restitution = 0.0;
};

// Gap between the surfaces (negative = overlap) of spheres 0 and 1, or of sphere 0 and the floor.
double gap(const DemSolver& s, bool wall) {
  const auto& p = s.particles();
  if (wall) return p.position[0].z - p.radius[0] - s.domain().lo.z;
  return norm(p.position[0] - p.position[1]) - p.radius[0] - p.radius[1];
}

double normal_speed(const DemSolver& s, bool wall) {
  const auto& p = s.particles();
  if (wall) return p.velocity[0].z;
  const Vec3 n = (p.position[0] - p.position[1]) / norm(p.position[0] - p.position[1]);
  return dot(p.velocity[0] - p.velocity[1], n);
}

// Runs until the contact is over; crossing times interpolated linearly.
Collision collide(DemSolver& s, bool wall) {
  const double v_before = normal_speed(s, wall);
  double t_in = -1.0, t_out = -1.0;
  double g_prev = gap(s, wall), t_prev = s.time();
  for (int k = 0; k < 10'000'000 && t_out < 0.0; ++k) {
    s.step();
    const double g = gap(s, wall);
    if (t_in < 0.0 && g < 0.0) t_in = t_prev + (s.time() - t_prev) * g_prev / (g_prev - g);
    if (t_in >= 0.0 && g_prev < 0.0 && g >= 0.0) t_out = t_prev + (s.time() - t_prev) * g_prev / (g_prev - g);
    g_prev = g;
    t_prev = s.time();
  }
  s.step();
  return {t_out - t_in, -normal_speed(s, wall) / v_before};
}

struct Case {
  const char* name;
  const char* damping;
  double parameter;  // e or gamma_n
  double radius_ratio;
  bool wall;
};

class SpringDashpot : public ::testing::TestWithParam<Case> {};

TEST_P(SpringDashpot, DurationAndRestitutionMatchTheory) {
  const Case c = GetParam();
  const double r0 = 0.002, r1 = r0 * c.radius_ratio, rho = 1200.0, kn = 2000.0;
  const double m0 = rho * sphere_volume(r0), m1 = rho * sphere_volume(r1);
  const double m_eff = c.wall ? m0 : m0 * m1 / (m0 + m1);
  const ContactModel model = linear_model(kn, c.damping, c.parameter, "frictionless", m_eff);

  // Analytic: omega0^2 = kn/m_eff; damping rate beta = c_n / (2 m_eff).
  const double omega0 = std::sqrt(kn / m_eff);
  double beta = 0.0;
  if (std::string(c.damping) == "viscous") beta = 0.5 * c.parameter;
  if (std::string(c.damping) == "restitution") {
    const double l = std::log(c.parameter);
    beta = omega0 * (-l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l));
  }
  const double t_c = std::numbers::pi / std::sqrt(omega0 * omega0 - beta * beta);
  const double e = std::exp(-beta * t_c);

  ParticleStore p;
  const Domain domain = box({-0.05, -0.05, 0.0}, {0.05, 0.05, 0.1}, c.wall ? "zlo" : "");
  if (c.wall) {
    p.add(sphere({0.0, 0.0, r0 + 1e-4}, {0.0, 0.0, -0.1}, r0, rho));
  } else {
    p.add(sphere({r0 + 1e-4, 0.0, 0.05}, {-0.05, 0.0, 0.0}, r0, rho));
    p.add(sphere({-r1 - 1e-4, 0.0, 0.05}, {0.05, 0.0, 0.0}, r1, rho));
  }
  SolverSettings st = settings(t_c / 2000.0, {}, 0.1 * r0);
  DemSolver solver(domain, model, st, p);
  EXPECT_NEAR(model.contact_time() / t_c, 1.0, c.radius_ratio == 1.0 || c.wall ? 1e-12 : 1.0);

  const Collision got = collide(solver, c.wall);
  const double duration_error = std::fabs(got.duration / t_c - 1.0);
  const double restitution_error = std::fabs(got.restitution / e - 1.0);
  std::printf("[%s] t_c %.6e s (analytic %.6e), e %.6f (analytic %.6f): errors %.2e, %.2e\n", c.name, got.duration,
              t_c, got.restitution, e, duration_error, restitution_error);
  EXPECT_LT(duration_error, 0.01);
  EXPECT_LT(restitution_error, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Dem, SpringDashpot,
                         ::testing::Values(Case{"restitution_e05_pair", "restitution", 0.5, 1.0, false},
                                           Case{"restitution_e03_unequal_pair", "restitution", 0.3, 1.5, false},
                                           Case{"viscous_gamma2000_pair", "viscous", 2000.0, 1.0, false},
                                           Case{"restitution_e07_wall", "restitution", 0.7, 1.0, true},
                                           Case{"elastic_wall", "none", 0.0, 1.0, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace laden::dem
