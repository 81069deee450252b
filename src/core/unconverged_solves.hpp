// Linear solves that ended above their tolerance: what a solver that has them
// (the FVM) reports and the run loop counts (series.csv, summary.json, log).
#pragma once
#include <cstdint>
#include <string>

namespace laden {

struct UnconvergedSolves {
  std::uint64_t last_step = 0;  // in the last step
  std::uint64_t total = 0;      // since the solver was set up (a restart counts afresh)
  std::string last;             // the latest one: equation, time, residual, tolerance, iterations
};

}  // namespace laden
