// Runs a paper case with fluid.method = "fvm" (the DEM-FVM coupling) through
// the library: the schema of the coupled SPH runner, the run loop, summary.json.
#pragma once
#include <chrono>
#include <cstdio>

#include "coupled_simulation.hpp"
#include "sph_dem_case_runner.hpp"

namespace laden::test {

inline nlohmann::json run_fvm_dem_case(const std::string& case_file, std::vector<std::string> overrides,
                                       const std::filesystem::path& out_path, int threads = 0) {
  overrides.insert(overrides.begin(), "fluid.method=fvm");
  const Schema schema = coupled_schema();
  const Config config = Config::load(case_file, overrides, schema);
  const Domain domain = domain_from_config(config);
  std::filesystem::remove_all(out_path);
  io::OutputDir out(out_path);
  const auto start = std::chrono::steady_clock::now();
  auto simulation = run::make_coupled_simulation(config, domain, out);
  run::RunOptions options;
  options.case_name = std::filesystem::path(case_file).stem().string();
  options.version = "test";
  options.threads = threads;
  options.quiet = true;
  const int code = run::run_to_end(*simulation, config, out, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json summary;
  std::ifstream(out_path / "summary.json") >> summary;
  summary["exit_code"] = code;
  summary["test_wall_time"] = wall;
  std::printf("%s (%s): %.1f s wall\n", options.case_name.c_str(), out_path.filename().c_str(), wall);
  return summary;
}

}  // namespace laden::test
