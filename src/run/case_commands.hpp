// What `laden check` and `laden run` do with a case file and its --set
// overrides: the one entry point of the program (src/app/main.cpp) and of the
// Python module (python/), so both validate, refuse and run a case alike.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "memory_estimate.hpp"
#include "schema.hpp"

namespace laden::run {

struct CaseRequest {
  std::filesystem::path file;          // the case (TOML)
  std::vector<std::string> overrides;  // "key.path=value", as --set
};

// The case as `laden check` reports it.
struct CaseCheck {
  std::string case_name;  // case.name, or the file's stem
  std::string method;     // fluid.method
  double end_time = 0;    // of the simulation the case builds
  MemoryEstimate memory;
  std::vector<std::pair<std::string, Value>> parameters;  // every key in force (summary.json's "parameters")
  std::string resolved_toml;                              // case.resolved.toml
};

// Validates a case as a run would (schema, cross-key checks of the simulation
// and its [[monitors]], the memory limit), writing nothing. InputError (exit 2)
// for anything a run would refuse. `say` receives the memory estimate's line
// before the limit is checked, so a refusal still shows it.
CaseCheck check_case(const CaseRequest& request, const std::function<void(const std::string&)>& say = {});

struct RunRequest {
  CaseRequest input;
  std::filesystem::path out;      // empty: out/<case name>
  int threads = 0;                // OpenMP threads; 0: as set before (OMP_NUM_THREADS or all cores)
  std::filesystem::path restart;  // a checkpoint.bin to continue from; empty: a fresh run
  std::string version;            // written to the log and summary.json
  bool quiet = false;             // no progress lines on stdout
};

struct RunOutcome {
  int exit_code = 0;         // run_to_end's: ok, numerical_failure, internal, 128 + signal
  std::filesystem::path out;  // the run folder
};

// Runs a case to its end time. InputError, before anything is written, for
// bad input (also a --restart checkpoint that does not fit); once the run has
// started every failure is an exit code and a summary.json with its reason.
RunOutcome run_case(const RunRequest& request);

}  // namespace laden::run
