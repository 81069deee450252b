// Runs one of the paper's case files (cases/paper/NAME.toml) through the
// laden program, as a user would, on one thread, into
// <temp>/<folder>/<out_name> (cleared first): its exit code, console output
// and summary.json. Shared by the SPH validation tests of this folder.
#pragma once
#include <cstdlib>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace laden::testing {

struct PaperCaseRun {
  int exit_code = -1;
  std::filesystem::path out;
  std::string output;
  nlohmann::json summary;
};

inline PaperCaseRun run_paper_case(const std::string& folder, const std::string& name, const std::string& out_name,
                                   const std::vector<std::string>& sets, const std::string& extra = "") {
  namespace fs = std::filesystem;
  PaperCaseRun r;
  // The process id in the folder: two checkouts' suites running at once on
  // one machine do not share a run folder either.
  r.out = fs::temp_directory_path() / (folder + "." + std::to_string(::getpid())) / out_name;
  fs::remove_all(r.out);
  fs::create_directories(r.out.parent_path());
  std::string command = std::string(LADEN_BINARY) + " run " + LADEN_SOURCE_DIR + "/cases/paper/" + name +
                        ".toml --out " + r.out.string() + " --threads 1 " + extra;
  for (const auto& s : sets) command += " --set '" + s + "'";
  const fs::path log = r.out.string() + ".log";
  const int status = std::system((command + " > " + log.string() + " 2>&1").c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  r.output = text.str();
  if (fs::exists(r.out / "summary.json")) r.summary = nlohmann::json::parse(std::ifstream(r.out / "summary.json"));
  return r;
}

}  // namespace laden::testing
