#include "monitor_time_mean.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::run {

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
}

MonitorTimeMean::MonitorTimeMean(std::size_t columns, double mean_from)
    : mean_from_(mean_from),
      first_time_(not_a_number),
      last_time_(not_a_number),
      integral_(columns, 0.0),
      span_(columns, 0.0),
      previous_(columns, not_a_number),
      finite_sum_(columns, 0.0),
      finite_count_(columns, 0.0) {}

void MonitorTimeMean::add(double t, const std::vector<double>& values) {
  if (values.size() != integral_.size()) throw std::logic_error("MonitorTimeMean::add: wrong number of values");
  if (t < mean_from_) return;
  const double dt = rows_ > 0 ? t - last_time_ : 0.0;
  for (std::size_t c = 0; c < values.size(); ++c) {
    const double f = values[c];
    if (std::isfinite(f) && std::isfinite(previous_[c]) && rows_ > 0) {
      integral_[c] += 0.5 * dt * (previous_[c] + f);
      span_[c] += dt;
    }
    if (std::isfinite(f)) {
      finite_sum_[c] += f;
      finite_count_[c] += 1.0;
    }
    previous_[c] = std::isfinite(f) ? f : not_a_number;
  }
  if (rows_ == 0) first_time_ = t;
  last_time_ = t;
  ++rows_;
}

std::vector<double> MonitorTimeMean::means() const {
  std::vector<double> m(integral_.size());
  for (std::size_t c = 0; c < m.size(); ++c) m[c] = span_[c] > 0.0             ? integral_[c] / span_[c]
           : finite_count_[c] > 0.0 ? finite_sum_[c] / finite_count_[c]
                                    : not_a_number;
  return m;
}

void MonitorTimeMean::save(io::CheckpointWriter& out) const {
  out.value(rows_);
  out.value(first_time_);
  out.value(last_time_);
  out.array(integral_);
  out.array(span_);
  out.array(previous_);
  out.array(finite_sum_);
  out.array(finite_count_);
}

void MonitorTimeMean::load(io::CheckpointReader& in) {
  const std::size_t columns = integral_.size();
  rows_ = in.value<std::uint64_t>();
  first_time_ = in.value<double>();
  last_time_ = in.value<double>();
  integral_ = in.array<double>();
  span_ = in.array<double>();
  previous_ = in.array<double>();
  finite_sum_ = in.array<double>();
  finite_count_ = in.array<double>();
  for (const auto* v : {&integral_, &span_, &previous_, &finite_sum_, &finite_count_})
    if (v->size() != columns)
      throw InputError(fmt::format("checkpoint: a monitor's time mean holds {} values for {} columns; expected a "
                                   "checkpoint this program wrote",
                                   v->size(), columns));
}

}  // namespace laden::run
