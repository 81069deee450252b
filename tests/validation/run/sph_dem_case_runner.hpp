// Runs a coupled SPH-DEM case file through the library (the same schema and
// run loop as the program) and returns its summary.json.
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "case_keys.hpp"
#include "dem_simulation.hpp"
#include "domain.hpp"
#include "drag_law.hpp"
#include "fvm_simulation.hpp"
#include "runner.hpp"
#include "sph_dem_simulation.hpp"
#include "sph_simulation.hpp"

namespace laden::test {

inline Schema coupled_schema() {
  Schema schema;
  run::declare_case_keys(schema);
  declare_domain_keys(schema);
  run::declare_dem_keys(schema);
  run::declare_sph_keys(schema);
  run::declare_fvm_keys(schema);
  run::declare_sph_dem_keys(schema);
  coupling::declare_drag_keys(schema);
  return schema;
}

inline nlohmann::json run_coupled_case(const std::string& case_file, const std::vector<std::string>& overrides,
                                       const std::filesystem::path& out_path, int threads = 0) {
  const Schema schema = coupled_schema();
  const Config config = Config::load(case_file, overrides, schema);
  const Domain domain = domain_from_config(config);
  std::filesystem::remove_all(out_path);
  io::OutputDir out(out_path);
  auto simulation = run::make_sph_dem_simulation(config, domain, out);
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
