#include <gtest/gtest.h>

#include <cmath>

#include "equation_of_state.hpp"

using laden::sph::TaitEquationOfState;

TEST(TaitEquationOfState, ReferenceDensityGivesBackgroundPressure) {
  const TaitEquationOfState eos{1000.0, 10.0, 7.0, 1e-5};
  EXPECT_DOUBLE_EQ(eos.pressure(1000.0, 1.0), 1e-5);
  // eq:state with eps: the superficial density eps rho0 is at rest pressure.
  EXPECT_NEAR(eos.pressure(779.0, 0.779), 1e-5, 1e-12);
}

TEST(TaitEquationOfState, MatchesTheFormulaAndInverts) {
  const TaitEquationOfState eos{1000.0, 20.0, 7.0, 0.0};
  const double rho = 1003.0;
  EXPECT_NEAR(eos.pressure(rho, 1.0), 1000.0 * 400.0 / 7.0 * (std::pow(1.003, 7.0) - 1.0), 1e-9);
  EXPECT_NEAR(eos.density_at(eos.pressure(rho, 1.0)), rho, 1e-9);
  // Linearised: dp/drho = c^2 at rho0.
  EXPECT_NEAR((eos.pressure(1000.001, 1.0) - eos.pressure(999.999, 1.0)) / 0.002, 400.0, 1e-3);
}
