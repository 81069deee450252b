// When a monitor writes a row: at multiples k * interval of simulated time,
// k = 0, 1, ..., on the first observation at or after each (within 1e-9 of an
// interval). A counter, not a running sum, keeps the times exact over long
// runs (as the runner's own schedules do).
#pragma once
#include <cstdint>

namespace laden::run {

struct MonitorSchedule {
  double interval = 0.0;
  std::uint64_t next = 0;  // index of the next row

  bool due(double t) const { return interval > 0.0 && t >= double(next) * interval - 1e-9 * interval; }
  void advance_past(double t) {
    while (due(t)) ++next;
  }
};

}  // namespace laden::run
