// The run loop, driven by a small oscillator simulation: exact restart,
// schedules, and the failure path that keeps the last good checkpoint.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstring>
#include <fstream>

#include "case_keys.hpp"
#include "program.hpp"
#include "errors.hpp"
#include "runner.hpp"

namespace laden::run {
namespace {

class Oscillator : public Simulation {
 public:
  Oscillator(double end_time, double fail_at) : end_(end_time), fail_at_(fail_at) {}
  double time() const override { return steps_ * dt_; }
  double end_time() const override { return end_; }
  std::uint64_t step_count() const override { return steps_; }
  void advance() override {
    if (time() >= fail_at_) throw NumericalError("oscillator position is NaN");
    v_ -= x_ * dt_;  // symplectic Euler of x'' = -x
    x_ += v_ * dt_;
    ++steps_;
  }
  std::vector<std::string> series_columns() const override { return {"x", "v"}; }
  std::vector<double> series_values() const override { return {x_, v_}; }
  std::vector<FrameFile> write_frame(io::OutputDir& out, int frame) override {
    const std::string name = "vtk/x_" + std::to_string(frame) + ".txt";
    std::ofstream(out.file(name)) << x_;
    return {{"oscillator", name}};
  }
  void save(io::CheckpointWriter& w) const override {
    w.tag("oscillator");
    w.value(x_);
    w.value(v_);
    w.value(steps_);
  }
  void load(io::CheckpointReader& r) override {
    r.tag("oscillator");
    x_ = r.value<double>();
    v_ = r.value<double>();
    steps_ = r.value<std::uint64_t>();
  }
  void finish(io::OutputDir&, nlohmann::json& results) override { results["x"] = x_; }
  double x_ = 1.0, v_ = 0.0;

 private:
  double dt_ = 1e-3, end_, fail_at_;
  std::uint64_t steps_ = 0;
};

// The program's schema: the run loop reads the container and the [[monitors]] too.
Config case_config(double end_time, const std::vector<std::string>& overrides = {}) {
  const Schema schema = full_schema();
  return Config::parse("[case]\nend_time = " + std::to_string(end_time) +
                           "\ncheckpoint_interval = 0.25\n[domain]\nlo = [0.0, 0.0, 0.0]\nhi = [1.0, 1.0, 1.0]\n",
                       "case.toml", overrides, schema);
}

std::filesystem::path fresh(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("laden_runner_" + name);
  std::filesystem::remove_all(p);
  return p;
}

RunOptions quiet_options() {
  RunOptions o;
  o.case_name = "osc";
  o.quiet = true;
  return o;
}

TEST(Runner, RestartContinuesBitForBit) {
  const auto config_long = case_config(2.0), config_half = case_config(1.0);
  Oscillator straight(2.0, 1e9);
  io::OutputDir out_a(fresh("a"));
  ASSERT_EQ(run_to_end(straight, config_long, out_a, quiet_options()), exit_code::ok);

  Oscillator first(1.0, 1e9);
  io::OutputDir out_b(fresh("b"));
  ASSERT_EQ(run_to_end(first, config_half, out_b, quiet_options()), exit_code::ok);
  Oscillator second(2.0, 1e9);
  io::OutputDir out_c(fresh("c"));
  auto options = quiet_options();
  options.restart = out_b.root() / "checkpoint.bin";
  ASSERT_EQ(run_to_end(second, config_long, out_c, options), exit_code::ok);

  EXPECT_EQ(second.step_count(), straight.step_count());
  EXPECT_EQ(std::memcmp(&second.x_, &straight.x_, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&second.v_, &straight.v_, sizeof(double)), 0);
}

TEST(Runner, FailureKeepsLastGoodCheckpointAndReportsIt) {
  Oscillator sim(2.0, 0.6);
  io::OutputDir out(fresh("fail"));
  EXPECT_EQ(run_to_end(sim, case_config(2.0), out, quiet_options()), exit_code::numerical_failure);
  ASSERT_TRUE(std::filesystem::exists(out.root() / "checkpoint.bin"));
  // The checkpoint is the last one before the failure (t = 0.5) and resumes.
  Oscillator resumed(2.0, 1e9);
  io::OutputDir out_resumed(fresh("resumed"));
  auto options = quiet_options();
  options.restart = out.root() / "checkpoint.bin";
  ASSERT_EQ(run_to_end(resumed, case_config(2.0), out_resumed, options), exit_code::ok);
  const auto resumed_summary = nlohmann::json::parse(std::ifstream(out_resumed.root() / "summary.json"));
  EXPECT_EQ(resumed_summary["status"], "completed");
  std::ifstream summary(out.root() / "summary.json");
  const auto json = nlohmann::json::parse(summary);
  EXPECT_EQ(json["status"], "failed");
  EXPECT_NE(json["reason"].get<std::string>().find("NaN"), std::string::npos);
  EXPECT_EQ(json["exit_code"], exit_code::numerical_failure);
  EXPECT_EQ(json["failure"], "numerical");
  EXPECT_DOUBLE_EQ(json["checkpoint"]["time"].get<double>(), 0.5);
  EXPECT_TRUE(json["results"].empty());  // no results from a failed run
}

TEST(Runner, FailureBeforeTheFirstIntervalLeavesTheStartCheckpoint) {
  Oscillator sim(2.0, 0.1);  // fails before the first checkpoint interval, 0.25
  io::OutputDir out(fresh("fail_early"));
  EXPECT_EQ(run_to_end(sim, case_config(2.0), out, quiet_options()), exit_code::numerical_failure);
  const auto json = nlohmann::json::parse(std::ifstream(out.root() / "summary.json"));
  EXPECT_DOUBLE_EQ(json["checkpoint"]["time"].get<double>(), 0.0);
  Oscillator resumed(2.0, 1e9), straight(2.0, 1e9);
  io::OutputDir out_resumed(fresh("fail_early_resumed")), out_straight(fresh("fail_early_straight"));
  auto options = quiet_options();
  options.restart = out.root() / "checkpoint.bin";
  ASSERT_EQ(run_to_end(resumed, case_config(2.0), out_resumed, options), exit_code::ok);
  ASSERT_EQ(run_to_end(straight, case_config(2.0), out_straight, quiet_options()), exit_code::ok);
  EXPECT_EQ(std::memcmp(&resumed.x_, &straight.x_, sizeof(double)), 0);
}

// An error that is not numerical, after the start: internal (exit 1), never
// bad input (exit 2), with a failed summary.
class BrokenOscillator : public Oscillator {
 public:
  using Oscillator::Oscillator;
  void advance() override {
    if (time() >= 0.3) throw InputError("a check that belongs before the start");
    Oscillator::advance();
  }
};

TEST(Runner, OtherErrorsAfterTheStartAreInternal) {
  BrokenOscillator sim(1.0, 1e9);
  io::OutputDir out(fresh("internal"));
  EXPECT_EQ(run_to_end(sim, case_config(1.0), out, quiet_options()), exit_code::internal);
  const auto json = nlohmann::json::parse(std::ifstream(out.root() / "summary.json"));
  EXPECT_EQ(json["status"], "failed");
  EXPECT_EQ(json["exit_code"], exit_code::internal);
  EXPECT_EQ(json["failure"], "internal");
  EXPECT_NE(json["reason"].get<std::string>().find("belongs before"), std::string::npos);
  EXPECT_DOUBLE_EQ(json["checkpoint"]["time"].get<double>(), 0.25);
}

TEST(Runner, RestartIntoAnotherCaseIsBadInput) {
  Oscillator first(1.0, 1e9);
  io::OutputDir out(fresh("identity"));
  ASSERT_EQ(run_to_end(first, case_config(1.0), out, quiet_options()), exit_code::ok);
  auto options = quiet_options();
  options.restart = out.root() / "checkpoint.bin";
  Oscillator second(2.0, 1e9);
  io::OutputDir out_other(fresh("identity_other"));
  try {
    run_to_end(second, case_config(2.0, {"fluid.viscosity=0.002"}), out_other, options);
    FAIL() << "a checkpoint of another case was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("another case"), std::string::npos) << what;
    EXPECT_NE(what.find("fluid.viscosity (0.001 in the checkpoint, 0.002 now)"), std::string::npos) << what;
  }
  // Run-control keys may change: a later end time, other intervals.
  Oscillator third(2.0, 1e9);
  io::OutputDir out_longer(fresh("identity_longer"));
  EXPECT_EQ(run_to_end(third, case_config(2.0, {"case.series_interval=0.01"}), out_longer, options),
            exit_code::ok);
}

// Reports an unconverged linear solve in every 10th step.
class StrugglingOscillator : public Oscillator {
 public:
  using Oscillator::Oscillator;
  void advance() override {
    Oscillator::advance();
    solves_.last_step = step_count() % 10 == 0 ? 1 : 0;
    solves_.total += solves_.last_step;
    if (solves_.last_step) solves_.last = "pressure did not converge at step " + std::to_string(step_count());
  }
  std::optional<UnconvergedSolves> unconverged_solves() const override { return solves_; }
  UnconvergedSolves solves_;
};

TEST(Runner, UnconvergedSolvesAreCountedInSeriesSummaryAndLog) {
  StrugglingOscillator sim(0.5, 1e9);  // 500 steps: 50 unconverged solves
  io::OutputDir out(fresh("unconverged"));
  ASSERT_EQ(run_to_end(sim, case_config(0.5), out, quiet_options()), exit_code::ok);
  std::ifstream series(out.root() / "series.csv");
  std::string header, line, last;
  std::getline(series, header);
  EXPECT_EQ(header, "t,x,v,unconverged_solves");
  while (std::getline(series, line)) last = line;
  EXPECT_EQ(last.substr(last.rfind(',') + 1), "50");
  const auto json = nlohmann::json::parse(std::ifstream(out.root() / "summary.json"));
  EXPECT_EQ(json["unconverged_solves"], 50);
  std::ifstream log(out.root() / "log.txt");
  int warnings = 0;
  bool said_more = false;
  while (std::getline(log, line)) {
    if (line.find("warning: step") != std::string::npos) ++warnings;
    if (line.find("further ones are counted") != std::string::npos) said_more = true;
  }
  EXPECT_EQ(warnings, 20);  // the first 20, then one line that says so
  EXPECT_TRUE(said_more);
}

TEST(Runner, WritesSeriesFramesAndSummary) {
  Oscillator sim(1.0, 1e9);
  io::OutputDir out(fresh("files"));
  ASSERT_EQ(run_to_end(sim, case_config(1.0), out, quiet_options()), exit_code::ok);
  std::ifstream series(out.root() / "series.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_EQ(header, "t,x,v");
  int rows = 0;
  for (std::string line; std::getline(series, line);) ++rows;
  EXPECT_EQ(rows, 501);  // t = 0 plus end_time/500 intervals
  EXPECT_TRUE(std::filesystem::exists(out.root() / "oscillator.pvd"));
  const auto json = nlohmann::json::parse(std::ifstream(out.root() / "summary.json"));
  EXPECT_EQ(json["status"], "completed");
  EXPECT_DOUBLE_EQ(json["parameters"]["case.end_time"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(json["results"]["x"].get<double>(), sim.x_);
}

}  // namespace
}  // namespace laden::run

namespace laden::run {
namespace {

TEST(Runner, StateDigestMatchesForIdenticalStatesOnly) {
  auto digest = [](double end, double x0, const std::string& dir) {
    Oscillator sim(end, 1e9);
    sim.x_ = x0;
    io::OutputDir out(fresh(dir));
    EXPECT_EQ(run_to_end(sim, case_config(end), out, quiet_options()), exit_code::ok);
    return nlohmann::json::parse(std::ifstream(out.root() / "summary.json"))["state_digest"].get<std::string>();
  };
  EXPECT_EQ(digest(1.0, 1.0, "d1"), digest(1.0, 1.0, "d2"));
  EXPECT_NE(digest(1.0, 1.0, "d3"), digest(1.0, 1.0 + 1e-15, "d4"));
}

}  // namespace
}  // namespace laden::run
