#include "fvm_dem_case_records.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "csv_writer.hpp"

namespace laden::run {

void SphereInOneCellRecord::observe(const CoupledProbe& probe, const fvm::Grid& grid, int axis, double down) {
  const auto& p = probe.solids().particles();
  const Vec3& x = p.position[0];
  const double r = p.radius[0];
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    const double h = grid.h(a), lo = grid.lo()[a];
    inside = inside && std::floor((x[a] - r - lo) / h) == std::floor((x[a] + r - lo) / h);
  }
  time_.push_back(probe.time());
  speed_.push_back(down * p.velocity[0][axis]);
  eps_.push_back(probe.solid_fluid_fraction(p.id[0]));
  inside_.push_back(inside ? 1.0 : 0.0);
}

void SphereInOneCellRecord::finish(const CoupledProbe& probe, nlohmann::json& results) const {
  if (!results.contains("window")) return;
  const double t0 = results["window"][0].get<double>(), t1 = results["window"][1].get<double>();
  double speed = 0.0, eps = 0.0, last_half_speed = 0.0;
  std::size_t n = 0, n_half = 0;
  // Also the second half of each stretch in one cell, where the velocity has relaxed to the new eps.
  std::size_t run_start = 0;
  for (std::size_t k = 0; k <= time_.size(); ++k) {
    const bool in = k < time_.size() && inside_[k] > 0.5 && time_[k] >= t0 && time_[k] <= t1;
    if (in) {
      speed += speed_[k], eps += eps_[k], ++n;
      continue;
    }
    if (k > run_start)
      for (std::size_t q = run_start + (k - run_start) / 2; q < k; ++q)
        if (inside_[q] > 0.5 && time_[q] >= t0 && time_[q] <= t1) last_half_speed += speed_[q], ++n_half;
    run_start = k + 1;
  }
  results["in_cell_samples"] = n;
  if (n == 0) return;
  const auto& p = probe.solids().particles();
  const double mean_eps = eps / n;
  const double analytic = analytic_terminal_velocity(probe.drag(), 2.0 * p.radius[0], p.density[0], mean_eps, probe.fluid());
  results["in_cell_terminal_velocity"] = speed / n;
  results["in_cell_terminal_velocity_relaxed"] = n_half ? last_half_speed / n_half : NAN;
  results["in_cell_fluid_fraction"] = mean_eps;
  results["in_cell_analytic_terminal_velocity"] = analytic;
  results["in_cell_relative_error"] = (speed / n - analytic) / analytic;
}

void SphereInOneCellRecord::save(io::CheckpointWriter& out) const {
  out.array(time_), out.array(speed_), out.array(eps_), out.array(inside_);
}
void SphereInOneCellRecord::load(io::CheckpointReader& in) {
  time_ = in.array<double>(), speed_ = in.array<double>(), eps_ = in.array<double>(), inside_ = in.array<double>();
}

void LayerFractionRecord::observe(const CoupledProbe& probe, int axis) {
  if (ids_.empty()) {
    ids_ = sphere_layers(probe.solids().particles(), axis).ids;  // ascending along the axis
    eps_.assign(ids_.size(), {});
  }
  time_.push_back(probe.time());
  for (std::size_t l = 0; l < ids_.size(); ++l) {
    double sum = 0.0;
    for (auto id : ids_[l]) sum += probe.solid_fluid_fraction(id);
    eps_[l].push_back(sum / static_cast<double>(ids_[l].size()));
  }
}

void LayerFractionRecord::finish(io::OutputDir& out, nlohmann::json& results, double down) const {
  std::vector<std::string> header{"t"};
  std::vector<std::vector<double>> columns{time_};
  std::vector<std::vector<double>> range;
  const std::size_t n = ids_.size();
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t l = down < 0 ? q : n - 1 - q;  // from the bottom up
    header.push_back("layer_" + std::to_string(q + 1));
    columns.push_back(eps_[l]);
    const auto [lo, hi] = std::minmax_element(eps_[l].begin(), eps_[l].end());
    range.push_back({eps_[l].empty() ? NAN : *lo, eps_[l].empty() ? NAN : *hi});
  }
  io::write_csv(out.file("profiles/layer_eps_vs_time.csv"), header, columns);
  results["layer_fluid_fraction_range"] = range;
}

void LayerFractionRecord::save(io::CheckpointWriter& out) const {
  out.value<std::uint64_t>(ids_.size());
  for (const auto& l : ids_) out.array(l);
  out.array(time_);
  for (const auto& e : eps_) out.array(e);
}
void LayerFractionRecord::load(io::CheckpointReader& in) {
  ids_.resize(in.value<std::uint64_t>());
  for (auto& l : ids_) l = in.array<std::int64_t>();
  time_ = in.array<double>();
  eps_.assign(ids_.size(), {});
  for (auto& e : eps_) e = in.array<double>();
}

void BlockVelocityRecord::observe(const CoupledProbe& probe, int axis, double down) {
  const auto& s = probe.solids();
  const double v = s.clumps().empty() ? s.particles().velocity[0][axis] : s.clumps().velocity(0)[axis];
  time_.push_back(probe.time());
  speed_.push_back(down * v);
}

void BlockVelocityRecord::finish(nlohmann::json& results) const {
  if (!results.contains("window") || !results["window"][0].is_number() || !results["window"][1].is_number()) return;
  const double t0 = results["window"][0].get<double>(), t1 = results["window"][1].get<double>();
  if (!std::isfinite(t0) || !std::isfinite(t1)) return;  // no steady settling in the run (NaN in memory)
  double lo = INFINITY, hi = -INFINITY, sum = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < time_.size(); ++k) {
    if (time_[k] < t0 || time_[k] > t1) continue;
    lo = std::min(lo, speed_[k]), hi = std::max(hi, speed_[k]), sum += speed_[k], ++n;
  }
  if (n == 0) return;
  results["velocity_range"] = {lo, hi};
  results["velocity_oscillation"] = (hi - lo) / (sum / double(n));
}

void BlockVelocityRecord::save(io::CheckpointWriter& out) const { out.array(time_), out.array(speed_); }
void BlockVelocityRecord::load(io::CheckpointReader& in) { time_ = in.array<double>(), speed_ = in.array<double>(); }

}  // namespace laden::run
