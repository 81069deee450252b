#include <gtest/gtest.h>

#include <cmath>

#include "time_step.hpp"

using laden::sph::TimeStepRule;

TEST(TimeStepRule, TakesTheSmallestCriterion) {
  const TimeStepRule rule;  // 0.25, 0.125, 0.25
  // Poiseuille: h = 0.24 mm, c = 10, nu = 5e-4: CFL 6e-6 s < viscous 1.44e-5 s.
  EXPECT_NEAR(rule.step(0.24e-3, 10.0, 0.0, 5e-4, 10.0), 0.25 * 0.24e-3 / 10.0, 1e-18);
  // Cylinder lattice: h = 2.4 mm, c = 5.77e-4, nu = 1e-6: viscous 0.72 s.
  EXPECT_NEAR(rule.step(2.4e-3, 5.77e-4, 1e-4, 1e-6, 1.5e-7), 0.125 * 2.4e-3 * 2.4e-3 / 1e-6, 1e-12);
  // Force criterion.
  EXPECT_NEAR(rule.step(1e-3, 1.0, 0.0, 0.0, 1e6), 0.25 * std::sqrt(1e-3 / 1e6), 1e-15);
  TimeStepRule capped;
  capped.maximum = 1e-7;
  EXPECT_EQ(capped.step(0.24e-3, 10.0, 0.0, 5e-4, 10.0), 1e-7);
}
