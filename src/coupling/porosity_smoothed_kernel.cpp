#include "porosity_smoothed_kernel.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::coupling {

namespace {

// Cumulative integral of the unit triangle kernel (1 - |s|) on [-1, 1].
double hat_cdf(double s) {
  if (s <= -1.0) return 0.0;
  if (s >= 1.0) return 1.0;
  return s <= 0.0 ? 0.5 * (1.0 + s) * (1.0 + s) : 1.0 - 0.5 * (1.0 - s) * (1.0 - s);
}

}  // namespace

PorositySmoothedKernel::PorositySmoothedKernel(Vec3 lo, Vec3 hi, std::array<int, 3> cells,
                                               std::array<bool, 3> periodic, Vec3 half_width)
    : lo_(lo), cells_(cells), periodic_(periodic) {
  for (int a = 0; a < 3; ++a) {
    if (cells_[a] < 1 || !(hi[a] > lo[a])) throw InputError("smoothed porosity: empty grid");
    h_[a] = (hi[a] - lo[a]) / cells_[a];
    L_[a] = half_width[a];
    const double length = hi[a] - lo[a];
    if (!(L_[a] > 0.0) || L_[a] > length || 2.0 * L_[a] / h_[a] + 2.0 > max_cells_per_axis)
      throw InputError(fmt::format("fvm.porosity.smoothing_length = {} m: expected a kernel half-width above 0, at "
                                   "most the box length {} m and at most {} cells ({} m) along axis {}",
                                   L_[a], length, (max_cells_per_axis - 2) / 2, 0.5 * (max_cells_per_axis - 2) * h_[a],
                                   "xyz"[a]));
  }
}

PorositySmoothedKernel::Axis PorositySmoothedKernel::axis_weights(int a, double x) const {
  Axis w;
  const int n = cells_[a];
  const double h = h_[a], L = L_[a];
  const int first = static_cast<int>(std::floor((x - L - lo_[a]) / h));
  const int last = static_cast<int>(std::floor((x + L - lo_[a]) / h));
  for (int k = first; k <= last; ++k) {
    const double left = lo_[a] + k * h;
    const double weight = hat_cdf((left + h - x) / L) - hat_cdf((left - x) / L);
    if (weight <= 0.0) continue;
    int cell = k;
    if (periodic_[a]) {
      cell %= n;
      if (cell < 0) cell += n;
    } else {
      // Mirror the part beyond a face back into the box (L <= the box length: one fold at most).
      if (cell < 0) cell = -1 - cell;
      if (cell >= n) cell = 2 * n - 1 - cell;
      if (cell < 0 || cell >= n) continue;  // a point far outside the box
    }
    w.cell[w.count] = cell;
    w.weight[w.count] = weight;
    ++w.count;
  }
  return w;
}

void PorositySmoothedKernel::compute(std::span<const Vec3> centres, std::span<const double> radii,
                                     std::vector<double>& fluid_fraction) const {
  if (centres.size() != radii.size()) throw std::logic_error("PorositySmoothedKernel: centres and radii differ in size");
  std::vector<double> solid(cell_count(), 0.0);
  for (std::size_t p = 0; p < centres.size(); ++p) {
    const double r = radii[p];
    const double volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    for_each_weight(centres[p], [&](std::size_t c, double w) { solid[c] += w * volume; });
  }
  const double inverse_volume = 1.0 / cell_volume();
  fluid_fraction.resize(cell_count());
  for (std::size_t c = 0; c < cell_count(); ++c) fluid_fraction[c] = 1.0 - solid[c] * inverse_volume;
}

}  // namespace laden::coupling
