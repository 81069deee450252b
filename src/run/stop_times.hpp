// Times a variable-step simulation must land on exactly: checkpoints (so a
// restart is bit for bit the run that went on), analysis times, release and
// end of settling. Shared by every Simulation of src/run.
#pragma once
#include <set>

namespace laden::run {

class StopTimes {
 public:
  void add(double t) { times_.insert(t); }

  // Where a step of at most `step` from `now` ends: on the next stop after
  // `now`, or on `end_time`, when the step reaches it or would stop just short
  // of it (within 1e-3 of a step, stretched onto it rather than leaving a sliver).
  double step_end(double now, double step, double end_time) const {
    double target = now + step;
    if (const auto next = times_.upper_bound(now); next != times_.end() && target >= *next - 1e-3 * step)
      target = *next;
    if (target >= end_time - 1e-3 * step) target = end_time;
    return target;
  }

 private:
  std::set<double> times_;
};

}  // namespace laden::run
