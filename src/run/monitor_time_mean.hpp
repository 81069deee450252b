// Running time means of a monitor's columns for summary.json: the trapezoid
// rule over the rows at t >= mean_from,
//   mean = sum_k (t_k+1 - t_k) (f_k + f_k+1) / 2 / (t_last - t_first),
// so unevenly spaced rows weigh by the time they span. Each column keeps its
// own sums: a NaN row (an empty slab) breaks the column's series there, the
// segments on either side of it count, the gap does not. Without two
// consecutive finite rows: the plain mean of the finite ones; none: NaN. The
// state is raw doubles, saved and restored exactly (mean_from comes from the case).
#pragma once
#include <cstdint>
#include <vector>

#include "checkpoint.hpp"

namespace laden::run {

class MonitorTimeMean {
 public:
  MonitorTimeMean() = default;
  MonitorTimeMean(std::size_t columns, double mean_from);

  void add(double t, const std::vector<double>& values);
  std::vector<double> means() const;
  std::uint64_t rows() const { return rows_; }  // rows that entered the means
  double first_time() const { return first_time_; }  // NaN before the first row
  double last_time() const { return last_time_; }

  void save(io::CheckpointWriter& out) const;
  void load(io::CheckpointReader& in);

 private:
  double mean_from_ = 0.0;
  std::uint64_t rows_ = 0;
  double first_time_ = 0.0, last_time_ = 0.0;  // NaN once sized, until the first row
  // Per column: integral, time covered, last value (NaN: none or broken), sum and count of the finite values.
  std::vector<double> integral_, span_, previous_, finite_sum_, finite_count_;
};

}  // namespace laden::run
