// The paper's three coupled cases with fluid.method = "fvm" (issue 5): the
// DEM-FVM coupling on the paper's grids, against the force-balance analytic
// references of sph_dem_analytic.hpp (docs/fvm_coupling.md lists the figures).
#include <gtest/gtest.h>

#include <cmath>

#include "fvm_dem_case_runner.hpp"

namespace laden {
namespace {

std::filesystem::path output(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("laden_fvm_dem_" + name);
}

// One-way, d = 8 mm (the largest eps change between cells): while the sphere
// lies wholly in one cell, eps_i is the value the analytic line takes
// (0.935 for the paper's cell), and the terminal velocity matches it.
TEST(FvmDemSingleParticle, OneWayTerminalVelocityInsideOneCell) {
  const auto s = test::run_fvm_dem_case(test::paper_case("single_particle"),
                                        {"coupling.mode=one-way", "solids.diameter=0.008"}, output("sp8_one"));
  ASSERT_EQ(s["exit_code"], 0);
  const auto& r = s["results"];
  std::printf("d = 8 mm one-way: in-cell v = %.5f m/s (eps %.4f), analytic %.5f m/s, error %.3f%%; "
              "window mean %.5f m/s (eps %.4f), analytic %.5f\n",
              r["in_cell_terminal_velocity"].get<double>(), r["in_cell_fluid_fraction"].get<double>(),
              r["in_cell_analytic_terminal_velocity"].get<double>(), 100 * r["in_cell_relative_error"].get<double>(),
              r["terminal_velocity"].get<double>(), r["fluid_fraction_at_particle"].get<double>(),
              r["analytic_terminal_velocity"].get<double>());
  EXPECT_GT(r["in_cell_samples"].get<int>(), 10);
  EXPECT_NEAR(r["in_cell_fluid_fraction"].get<double>(), 0.935, 0.002);
  EXPECT_LT(std::abs(r["in_cell_relative_error"].get<double>()), 0.02);
  EXPECT_EQ(r["cell_faces"]["z"].size(), 7u);
}

}  // namespace
}  // namespace laden
