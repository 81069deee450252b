// Results do not depend on the thread count: reductions are blocked and summed
// in a fixed order, smoothers are colour-ordered. A grid above the parallel
// threshold (50k cells) so the OpenMP loops really split.
#include <gtest/gtest.h>
#include <omp.h>

#include "fvm_solver.hpp"

namespace laden::fvm {
namespace {

std::vector<double> run_cavity(int threads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(threads);
  std::array<BoundaryFace, 6> faces;
  faces[3].wall_velocity = Vec3{1.0, 0.0, 0.0};
  FvmSettings settings;
  settings.density = 1.0;
  settings.viscosity = 0.01;
  settings.gravity = Vec3{0.0, -1.0, 0.0};
  FvmSolver solver(Grid(Vec3{}, Vec3{0.1, 0.1, 0.12}, {38, 38, 36}, faces), settings);
  for (int s = 0; s < 2; ++s) solver.advance(solver.stable_time_step());
  omp_set_num_threads(saved);
  std::vector<double> values;
  for (const auto& u : solver.state().velocity) values.insert(values.end(), u.begin(), u.end());
  values.insert(values.end(), solver.state().pressure.begin(), solver.state().pressure.end());
  return values;
}

TEST(FvmThreads, OneAndTwoThreadsGiveTheSameBits) {
  const auto one = run_cavity(1);
  const auto two = run_cavity(2);
  ASSERT_EQ(one.size(), two.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < one.size(); ++i) differing += one[i] != two[i];
  EXPECT_EQ(differing, 0u);
}

}  // namespace
}  // namespace laden::fvm
