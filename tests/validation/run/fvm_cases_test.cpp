// The FVM case files of cases/fvm run through run::Simulation: the channel
// against its analytic centre-line velocity, the cavity writes a .vtr frame
// and a summary; a case without fvm.cells is an input error naming the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "case_keys.hpp"
#include "domain.hpp"
#include "errors.hpp"
#include "program.hpp"
#include "fvm_simulation.hpp"

namespace laden::run {
namespace {

// The program's own schema, as `laden run` validates cases.
Schema fvm_schema() { return full_schema(); }

std::string case_path(const std::string& name) { return std::string(LADEN_SOURCE_DIR) + "/cases/fvm/" + name; }

TEST(FvmCases, ChannelPoiseuilleCaseReachesTheAnalyticProfile) {
  const Schema schema = fvm_schema();
  const Config config = Config::load(case_path("channel_poiseuille.toml"), {}, schema);
  const Domain domain = domain_from_config(config);
  io::OutputDir out(std::filesystem::temp_directory_path() / "laden_fvm_channel_case");
  auto sim = make_fvm_simulation(config, domain, out);
  while (sim->time() < sim->end_time()) sim->advance();
  nlohmann::json results;
  sim->finish(out, results);
  // u(y) = g y (H - y) / (2 nu): mean over the channel g H^2 / (12 nu).
  const double g = 8.0e-4, H = 0.01, nu = 1.0e-6;
  const double mean = g * H * H / (12.0 * nu);
  const double u = results["mean_velocity"][0].get<double>();
  std::printf("channel case: mean velocity %.6e m/s, analytic %.6e m/s (error %.2e), %llu steps\n", u, mean,
              u / mean - 1.0, static_cast<unsigned long long>(sim->step_count()));
  EXPECT_NEAR(u / mean, 1.0, 0.01);
  EXPECT_EQ(results["cell_faces"]["y"].size(), 17u);
}

TEST(FvmCases, CavityWritesAFrameAndTheSeries) {
  const Schema schema = fvm_schema();
  const Config config = Config::load(case_path("lid_driven_cavity.toml"),
                                     {"fvm.cells=[8, 8, 8]", "case.end_time=0.01"}, schema);
  const Domain domain = domain_from_config(config);
  const auto dir = std::filesystem::temp_directory_path() / "laden_fvm_cavity_case";
  std::filesystem::remove_all(dir);
  io::OutputDir out(dir);
  auto sim = make_fvm_simulation(config, domain, out);
  while (sim->time() < sim->end_time()) sim->advance();
  EXPECT_EQ(sim->series_columns().size(), sim->series_values().size());
  const auto frames = sim->write_frame(out, 3);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(dir / frames[0].relative_file));
  EXPECT_NE(frames[0].relative_file.find(".vtr"), std::string::npos);
  nlohmann::json results;
  sim->finish(out, results);
  EXPECT_GT(results["max_speed"].get<double>(), 0.1);  // the lid drags the fluid
  EXPECT_LT(results["max_continuity_residual"].get<double>(), 1e-6);
  std::filesystem::remove_all(dir);
}

TEST(FvmCases, MissingCellsIsAnInputErrorNamingTheKey) {
  const Schema schema = fvm_schema();
  const Config config = Config::parse(
      "[case]\nend_time = 1.0\n[domain]\nlo = [0, 0, 0]\nhi = [1, 1, 1]\n[fluid]\nmethod = \"fvm\"\n", "inline.toml",
      {}, schema);
  const Domain domain = domain_from_config(config);
  io::OutputDir out(std::filesystem::temp_directory_path() / "laden_fvm_missing");
  try {
    make_fvm_simulation(config, domain, out);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fvm.cells"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace laden::run
