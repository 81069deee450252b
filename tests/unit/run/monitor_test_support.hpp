// Small cases for the monitor tests: a case file from its sections, the
// schema of the program, and the message of an InputError.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

#include "config.hpp"
#include "errors.hpp"
#include "program.hpp"

namespace laden::run::testing {

// A 1 x 1 x 2 m box, end time 1 s, the given fluid method, then `extra` (monitors, solids).
inline Config monitor_case(const std::string& method, const std::string& extra, const std::string& more_case = "") {
  const std::string text = "[case]\nend_time = 1.0\nseries_interval = 0.1\n" + more_case +
                           "\n[domain]\nlo = [0, 0, 0]\nhi = [1, 1, 2]\n[fluid]\nmethod = \"" + method + "\"\n" +
                           extra;
  return Config::parse(text, "case.toml", {}, full_schema());
}

inline std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

inline std::filesystem::path fresh_folder(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("laden_monitor_" + name);
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace laden::run::testing
