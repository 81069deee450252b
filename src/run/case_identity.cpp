#include "case_identity.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace laden::run {

const std::vector<std::string>& run_control_keys() {
  static const std::vector<std::string> keys{
      "case.name",
      "case.end_time",
      "case.output_interval",
      "case.series_interval",
      "case.checkpoint_interval",
      "case.progress_interval",
      "case.memory_limit",
      "case.vtk_format",
      "coupling.analysis.end_at_clearance",
      "dem.max_contacts",
      "parallel.balance_interval",
      "parallel.processors",
      "fvm.divergence_courant",
      "fvm.max_unconverged_solves",
      "sph.guard.max_density_deviation",
      "sph.guard.max_speed_ratio",
      "sph.guard.warn_speed_ratio",
  };
  return keys;
}

std::string case_identity(const Config& config) {
  const auto& skip = run_control_keys();
  std::vector<std::string> lines;
  for (const auto& [path, value] : config.resolved())
    if (std::find(skip.begin(), skip.end(), path) == skip.end()) lines.push_back(path + " = " + to_string(value));
  std::sort(lines.begin(), lines.end());
  std::string text;
  for (const auto& line : lines) text += line + '\n';
  return text;
}

namespace {

std::map<std::string, std::string> identity_values(const std::string& text) {
  std::map<std::string, std::string> values;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) values[line.substr(0, eq)] = line.substr(eq + 3);
  }
  return values;
}

}  // namespace

std::vector<std::string> identity_differences(const std::string& checkpoint, const std::string& now,
                                              std::size_t limit) {
  const auto before = identity_values(checkpoint), after = identity_values(now);
  std::map<std::string, std::pair<std::string, std::string>> differ;
  for (const auto& [key, value] : before) {
    const auto it = after.find(key);
    if (it == after.end()) differ[key] = {value, "not set"};
    else if (it->second != value) differ[key] = {value, it->second};
  }
  for (const auto& [key, value] : after)
    if (!before.count(key)) differ[key] = {"not set", value};
  std::vector<std::string> out;
  for (const auto& [key, values] : differ) {
    if (out.size() == limit) {
      out.push_back("...");
      break;
    }
    out.push_back(key + " (" + values.first + " in the checkpoint, " + values.second + " now)");
  }
  return out;
}

}  // namespace laden::run
