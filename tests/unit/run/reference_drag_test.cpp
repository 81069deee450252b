// The analytic references' drag (reference_drag.hpp) against hand values of
// the paper's equations and against the coupling's own laws: two
// implementations written apart must agree, so a slip in either shows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drag_di_felice.hpp"
#include "reference_drag.hpp"

namespace laden::run {
namespace {

constexpr double pi = std::numbers::pi;

TEST(ReferenceDrag, DiFeliceHandValueAtTheChiPeak) {
  // Re = 10^1.5: chi = 3.7 - 0.65 = 3.05 (eq:DeFelice_ksi); C_d = (0.63 + 4.8 / sqrt(Re))^2.
  const FluidProperties water{1000.0, 1e-3, 9.81};
  const double d = 1e-3, eps = 0.5;
  const double re = std::pow(10.0, 1.5);
  const double speed = re * (1e-6) / (eps * d);
  const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
  const double expected = cd * 1000.0 * pi * d * d * speed * speed * std::pow(eps, 2.0 - 3.05) / 8.0;
  EXPECT_NEAR(ReferenceDrag("di_felice").force(d, eps, speed, water), expected, 1e-12 * expected);
}

TEST(ReferenceDrag, StokesHandValue) {
  const FluidProperties oil{900.0, 0.1, 9.81};
  EXPECT_NEAR(ReferenceDrag("stokes").force(2e-3, 0.8, 0.01, oil), 3 * pi * 0.1 * 2e-3 * 0.01 * std::pow(0.8, -1.7),
              1e-15);
}

TEST(ReferenceDrag, AgreesWithTheCouplingLawsOverReynoldsAndFraction) {
  const coupling::DiFeliceDrag di_felice;
  const coupling::StokesDrag stokes;
  for (const char* law : {"di_felice", "stokes"}) {
    const ReferenceDrag reference(law);
    const coupling::DragLaw& coupled = std::string(law) == "stokes" ? static_cast<const coupling::DragLaw&>(stokes)
                                                                     : di_felice;
    for (double eps : {0.35, 0.6, 0.9, 1.0})
      for (double speed : {1e-5, 1e-3, 0.1, 3.0}) {
        const FluidProperties fluid{1000.0, 1e-3, 9.81};
        coupling::DragInput in;
        in.relative_velocity = Vec3{0.0, speed, 0.0};
        in.diameter = 4e-3;
        in.fluid_fraction = eps;
        in.fluid_density = fluid.density;
        in.fluid_viscosity = fluid.viscosity;
        const double expected = norm(coupled.evaluate(in).force);
        EXPECT_NEAR(reference.force(4e-3, eps, speed, fluid), expected, 1e-12 * expected) << law << " " << eps;
      }
  }
}

TEST(ReferenceDrag, UnknownLawGivesNoReference) {
  EXPECT_FALSE(ReferenceDrag("beetstra").known());
  EXPECT_TRUE(std::isnan(ReferenceDrag("beetstra").force(1e-3, 0.5, 0.1, FluidProperties{})));
}

}  // namespace
}  // namespace laden::run
