// Di Felice drag (eq:DiFelice, eq:DiFelice_DragCoef, eq:DeFelice_ksi) against
// values computed by hand (calculator, 4 mm sphere in water, eps = 0.779).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drag_di_felice.hpp"
#include "errors.hpp"
#include "schema.hpp"

namespace laden::coupling {
namespace {

DragInput water(Vec3 relative, double eps) {
  DragInput in;
  in.relative_velocity = relative;
  in.diameter = 0.004;
  in.fluid_fraction = eps;
  in.fluid_density = 1000.0;
  in.fluid_viscosity = 1.0e-3;
  return in;
}

TEST(DiFeliceDrag, CoefficientAndExponentByHand) {
  // Re = 311.6: C_d = (0.63 + 4.8 / 17.6522)^2 = 0.813461; chi = 3.303231.
  EXPECT_NEAR(DiFeliceDrag::drag_coefficient(311.6), 0.813461223880747, 1e-12);
  EXPECT_NEAR(DiFeliceDrag::chi(311.6), 3.303230932469631, 1e-12);
  // At Re = 10^1.5 the exponential is 1: chi = 3.05.
  EXPECT_NEAR(DiFeliceDrag::chi(std::pow(10.0, 1.5)), 3.05, 1e-12);
  EXPECT_DOUBLE_EQ(DiFeliceDrag::chi(0.0), 3.7);
}

TEST(DiFeliceDrag, ForceByHand) {
  const DiFeliceDrag law;
  // u_r = 0.1 m/s upward: Re = 311.6, F = 7.0773140e-5 N along +z.
  DragResult r = law.evaluate(water({0.0, 0.0, 0.1}, 0.779));
  EXPECT_NEAR(r.reynolds, 311.6, 1e-9);
  EXPECT_NEAR(r.force.z, 7.077313998341973e-05, 1e-15);
  EXPECT_DOUBLE_EQ(r.force.x, 0.0);
  EXPECT_NEAR(r.coefficient * 0.1, r.force.z, 1e-18);
  // Slow flow, u_r = 1e-4 m/s along -x: Re = 0.3116, F = 8.0065555e-9 N along -x.
  r = law.evaluate(water({-1e-4, 0.0, 0.0}, 0.779));
  EXPECT_NEAR(r.force.x, -8.00655547448901e-09, 1e-19);
}

TEST(DiFeliceDrag, FiniteAtRestAndLinearInTheStokesLimit) {
  const DiFeliceDrag law;
  const DragResult rest = law.evaluate(water({0.0, 0.0, 0.0}, 0.9));
  EXPECT_DOUBLE_EQ(rest.force.z, 0.0);
  // Re -> 0: F -> 1/8 * 4.8^2 * nu / (eps d) * rho pi d^2 eps^(2 - 3.7) u = 3 pi mu d u * 0.96 eps^(-2.7).
  EXPECT_NEAR(rest.coefficient, 3.0 * std::numbers::pi * 1e-3 * 0.004 * 0.96 * std::pow(0.9, -2.7), 1e-12);
}

TEST(DragRegistry, ChoosesByNameAndListsNamesOnError) {
  const DragLawRegistry registry = make_drag_law_registry();
  const Schema schema;  // the laws read no keys; coupling.drag is declared by run
  const Config config = Config::parse("", "test", {}, schema);
  EXPECT_EQ(registry.make("di_felice", config)->name(), "di_felice");
  EXPECT_EQ(registry.make("stokes", config)->name(), "stokes");
  try {
    registry.make("ergun", config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("di_felice"), std::string::npos);
  }
}

}  // namespace
}  // namespace laden::coupling
