// A linear solve that ends above its tolerance is counted per step and in all,
// and once the same equation has failed in max_unconverged_solves consecutive
// steps the solver stops with a NumericalError naming it. A fluid fraction
// below the floor in a step is a numerical failure, not bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "errors.hpp"
#include "fvm_solver.hpp"

namespace laden::fvm {
namespace {

// A closed box whose initial velocity is far from divergence free: the
// projection has real work in every step.
FvmSolver swirling_box(int pressure_iterations, int max_unconverged) {
  std::array<BoundaryFace, 6> faces;
  FvmSettings settings;
  settings.pressure.tolerance = 1e-12;
  settings.pressure.max_iterations = pressure_iterations;
  settings.max_unconverged_solves = max_unconverged;
  FvmSolver solver(Grid(Vec3{}, Vec3{1, 1, 1}, {6, 6, 6}, faces), settings);
  solver.set_velocity([](const Vec3& x) { return Vec3{std::sin(3.0 * x.y), std::cos(2.0 * x.z), x.x}; });
  return solver;
}

TEST(UnconvergedSolves, ConvergedStepsCountNothing) {
  FvmSolver solver = swirling_box(1000, 3);
  for (int s = 0; s < 5; ++s) solver.advance(1e-3);
  EXPECT_TRUE(solver.last_step().pressure.converged);
  EXPECT_EQ(solver.last_step().unconverged, 0);
  EXPECT_EQ(solver.unconverged_solves().total, 0u);
}

TEST(UnconvergedSolves, CountedAndStopAfterTheLimit) {
  FvmSolver solver = swirling_box(1, 3);
  solver.advance(1e-3);
  EXPECT_FALSE(solver.last_step().pressure.converged);
  EXPECT_EQ(solver.last_step().unconverged, 1);
  EXPECT_EQ(solver.unconverged_solves().last_step, 1u);
  EXPECT_NE(solver.unconverged_solves().last.find("pressure equation did not converge"), std::string::npos)
      << solver.unconverged_solves().last;
  solver.advance(1e-3);
  EXPECT_EQ(solver.unconverged_solves().total, 2u);
  try {
    solver.advance(1e-3);
    FAIL() << "the third unconverged pressure solve in a row did not stop the run";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("pressure equation did not converge in 3 consecutive steps"), std::string::npos) << what;
    EXPECT_NE(what.find("fvm.max_unconverged_solves = 3"), std::string::npos) << what;
  }
  EXPECT_EQ(solver.unconverged_solves().total, 3u);
}

TEST(UnconvergedSolves, ZeroOnlyCounts) {
  FvmSolver solver = swirling_box(1, 0);
  for (int s = 0; s < 6; ++s) solver.advance(1e-3);
  EXPECT_EQ(solver.unconverged_solves().total, 6u);
}

TEST(FluidFractionFloor, InAStepIsANumericalError) {
  FvmSolver solver = swirling_box(1000, 3);
  std::vector<double> eps(216, 0.8);
  solver.initialise_fluid_fraction(eps);
  eps[100] = 0.01;  // below the floor (FvmSettings::min_fluid_fraction)
  try {
    solver.set_fluid_fraction(eps);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("fluid fraction 0.01"), std::string::npos) << what;
    EXPECT_NE(what.find("cell (4, 4, 2)"), std::string::npos) << what;
  }
  EXPECT_THROW(solver.initialise_fluid_fraction(eps), InputError);  // at the start: bad input
}

}  // namespace
}  // namespace laden::fvm
