// The paper's SPH validation cases again with the fixed wall particles of
// Adami, Hu & Adams 2012 (sph.wall.model = "adami"), against the same
// tolerances as the paper's ghost walls (sph_cases_test.cpp, issue 3):
//   poiseuille   rel. L2 error < 3% at 1.2, 6, 30 ms; wall slip < 2% of the centre velocity
//                (Morris, Fox & Zhu 1997 series)
//   hydrostatic  pressure within 2% of rho g z deeper than 2h
// and a bit-exact restart: the wall particles are rebuilt from the geometry,
// only the fluid is saved.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "paper_case_run.hpp"

namespace fs = std::filesystem;

namespace {

using AdamiRun = laden::testing::PaperCaseRun;

AdamiRun run_adami(const std::string& name, const std::string& out_name, std::vector<std::string> sets,
                   const std::string& extra = "") {
  sets.push_back("sph.wall.model=\"adami\"");
  return laden::testing::run_paper_case("laden-sph-adami-validation", name, out_name, sets, extra);
}

}  // namespace

TEST(SphAdamiWalls, PoiseuilleMatchesMorrisSeries) {
  const AdamiRun r = run_adami("poiseuille", "poiseuille", {});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& profiles = r.summary["results"]["profiles"];
  ASSERT_EQ(profiles.size(), 3u);
  for (const auto& p : profiles) {
    const double t = p["t"];
    std::cout << "adami poiseuille t = " << t << ": rel. L2 error " << p["rel_l2_error"] << ", wall slip "
              << p["wall_slip_ratio"] << "\n";
    EXPECT_LT(p["rel_l2_error"].get<double>(), 0.03) << "t = " << t;
    EXPECT_LT(p["wall_slip_ratio"].get<double>(), 0.02) << "t = " << t;
  }
}

TEST(SphAdamiWalls, HydrostaticPressureFollowsRhoGZ) {
  const AdamiRun r = run_adami("hydrostatic", "hydrostatic", {});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& results = r.summary["results"];
  std::cout << "adami hydrostatic: max layer error " << results["max_relative_pressure_error"] << " over "
            << results["layers_checked"] << " layers deeper than 2h\n";
  EXPECT_LT(results["max_relative_pressure_error"].get<double>(), 0.02);
  EXPECT_GE(results["layers_checked"].get<int>(), 15);
}

TEST(SphAdamiWalls, RestartIsBitExact) {
  const std::vector<std::string> common{"sph.analysis.times=[0.0012, 0.003]", "case.checkpoint_interval=0.003"};
  auto whole = common;
  whole.push_back("case.end_time=0.006");
  const AdamiRun a = run_adami("poiseuille", "restart_whole", whole);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  auto half = common;
  half.push_back("case.end_time=0.003");
  const AdamiRun b = run_adami("poiseuille", "restart_half", half);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const AdamiRun c = run_adami("poiseuille", "restart_rest", whole, "--restart " + (b.out / "checkpoint.bin").string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  ASSERT_TRUE(a.summary.contains("state_digest"));
  EXPECT_EQ(a.summary["state_digest"], c.summary["state_digest"]);
  EXPECT_EQ(a.summary["results"]["profiles"], c.summary["results"]["profiles"]);
}
