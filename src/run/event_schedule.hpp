// Events at multiples k * interval of simulated time, k = 0, 1, ...: the run
// loop's series rows, frames and checkpoints, and each monitor's rows. An
// event is due on the first observation at or after its time (within 1e-9 of
// an interval); a counter, not a running sum, keeps the times exact over long
// runs. interval 0: never due.
#pragma once
#include <cstdint>

namespace laden::run {

struct EventSchedule {
  double interval = 0.0;
  std::uint64_t next = 0;  // index of the next event

  bool due(double t) const { return interval > 0.0 && t >= double(next) * interval - 1e-9 * interval; }
  void advance_past(double t) {
    while (due(t)) ++next;
  }
};

}  // namespace laden::run
