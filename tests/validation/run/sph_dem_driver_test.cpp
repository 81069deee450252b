// A driver for full-size runs of the coupled cases, disabled in ctest (one
// command line):
//   LADEN_CASE=cases/paper/porous_block_settling.toml LADEN_OUT=out/x
//   LADEN_SET="coupling.mode=one-way;solids.diameter=0.002"
//   validation_run --gtest_also_run_disabled_tests --gtest_filter='*Driver*'
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "sph_dem_case_runner.hpp"

namespace laden::test {
namespace {

TEST(SphDemDriver, DISABLED_RunCaseFromEnvironment) {
  const char* file = std::getenv("LADEN_CASE");
  const char* out = std::getenv("LADEN_OUT");
  ASSERT_TRUE(file && out) << "set LADEN_CASE and LADEN_OUT";
  std::vector<std::string> overrides;
  if (const char* set = std::getenv("LADEN_SET")) {
    std::stringstream ss(set);
    for (std::string item; std::getline(ss, item, ';');)
      if (!item.empty()) overrides.push_back(item);
  }
  const auto summary = run_coupled_case(file, overrides, out);
  std::cout << summary["results"].dump(2) << "\nwall_time_s " << summary["wall_time_s"] << "\n";
  EXPECT_EQ(summary["exit_code"], 0);
}

}  // namespace
}  // namespace laden::test
