// Runs a coupled SPH-DEM case file through the library (the same schema and
// run loop as the program) and returns its summary.json.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "domain.hpp"
#include "program.hpp"
#include "runner.hpp"
#include "coupled_simulation.hpp"

namespace laden::test {

// The program's own schema: every module's keys, as `laden run` validates them.
inline Schema coupled_schema() { return run::full_schema(); }

inline nlohmann::json run_coupled_case(const std::string& case_file, const std::vector<std::string>& overrides,
                                       const std::filesystem::path& out_path, int threads = 0) {
  const Schema schema = coupled_schema();
  const Config config = Config::load(case_file, overrides, schema);
  const Domain domain = domain_from_config(config);
  std::filesystem::remove_all(out_path);
  io::OutputDir out(out_path);
  auto simulation = run::make_coupled_simulation(config, domain, out);
  run::RunOptions options;
  options.case_name = std::filesystem::path(case_file).stem().string();
  options.version = "test";
  options.threads = threads;
  options.quiet = true;
  const int code = run::run_to_end(*simulation, config, out, options);
  nlohmann::json summary;
  std::ifstream(out_path / "summary.json") >> summary;
  summary["exit_code"] = code;
  return summary;
}

inline std::string paper_case(const std::string& name) {
  return std::string(LADEN_SOURCE_DIR) + "/cases/paper/" + name + ".toml";
}

}  // namespace laden::test
