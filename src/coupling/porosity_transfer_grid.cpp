#include "porosity_transfer_grid.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>

#include "errors.hpp"

namespace laden::coupling {

namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

std::int64_t wrap(std::int64_t i, std::int64_t n) {
  i %= n;
  return i < 0 ? i + n : i;
}

// floor / ceil without a libm call (the loops below run once per sub-cell row).
std::int64_t floor_to_int(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return i - (x < static_cast<double>(i) ? 1 : 0);
}
std::int64_t ceil_to_int(double x) {
  const auto i = static_cast<std::int64_t>(x);
  return i + (x > static_cast<double>(i) ? 1 : 0);
}

// Bits set in a word (SWAR; a portable build has no popcnt instruction).
int bit_count(std::uint64_t v) {
  v = v - ((v >> 1) & 0x5555555555555555ull);
  v = (v & 0x3333333333333333ull) + ((v >> 2) & 0x3333333333333333ull);
  v = (v + (v >> 4)) & 0x0f0f0f0f0f0f0f0full;
  return static_cast<int>((v * 0x0101010101010101ull) >> 56);
}

// Sets bits [first, last] of a row stored in consecutive 64-bit words.
template <bool atomic>
void set_bits(std::uint64_t* words, int first, int last) {
  while (first <= last) {
    const int w = first >> 6, b = first & 63;
    const int end = std::min(last, (w << 6) + 63) & 63;
    const std::uint64_t upper = end == 63 ? ~0ull : ((1ull << (end + 1)) - 1);
    const std::uint64_t lower = (1ull << b) - 1;
    if constexpr (atomic) std::atomic_ref<std::uint64_t>(words[w]).fetch_or(upper & ~lower, std::memory_order_relaxed);
    else words[w] |= upper & ~lower;
    first = (w + 1) << 6;
  }
}

}  // namespace

PorosityTransferGrid::PorosityTransferGrid(Vec3 lo, Vec3 hi, std::array<int, 3> cells,
                                           std::array<bool, 3> periodic, int subcells_per_axis)
    : lo_(lo), cells_(cells), periodic_(periodic), n_(subcells_per_axis) {
  if (n_ < 1 || n_ > 1024)
    throw InputError(fmt::format("fvm.subcells = {}: expected 1 to 1024 sub-cells per cell and axis", n_));
  for (int a = 0; a < 3; ++a) {
    if (cells_[a] < 1 || !(hi[a] > lo[a])) throw InputError("transfer grid: empty grid");
    sub_[a] = (hi[a] - lo[a]) / (double(cells_[a]) * n_);
  }
  words_per_row_ = (n_ + 63) / 64;
  words_per_cell_ = std::size_t(words_per_row_) * n_ * n_;
  subcell_volume_ = sub_[0] * sub_[1] * sub_[2];
  block_of_cell_.assign(cell_count(), -1);
  marked_.assign(cell_count(), 0);
}

std::uint64_t* PorosityTransferGrid::row_bits(std::size_t cell, int sy, int sz) {
  return pool_.data() + std::size_t(block_of_cell_[cell]) * words_per_cell_ +
         (std::size_t(sz) * n_ + sy) * words_per_row_;
}

PorosityTransferGrid::SphereBox PorosityTransferGrid::sphere_box(const Vec3& centre, double r) const {
  SphereBox box;
  box.centre = centre;
  box.radius = r;
  box.empty = !(r > 0.0);
  for (int a = 0; a < 3; ++a) {
    const std::int64_t total = std::int64_t(cells_[a]) * n_;
    const double L = total * sub_[a];
    Vec3& c = box.centre;
    if (periodic_[a]) c[a] -= L * std::floor((c[a] - lo_[a]) / L);
    // Sub-cell g has its centre at lo + (g + 0.5) h.
    box.first[a] = ceil_to_int((c[a] - r - lo_[a]) / sub_[a] - 0.5);
    box.last[a] = floor_to_int((c[a] + r - lo_[a]) / sub_[a] - 0.5);
    if (periodic_[a]) {
      box.last[a] = std::min(box.last[a], box.first[a] + total - 1);  // a sphere wider than the box
    } else {
      box.first[a] = std::max<std::int64_t>(box.first[a], 0);
      box.last[a] = std::min<std::int64_t>(box.last[a], total - 1);
    }
    if (box.first[a] > box.last[a]) box.empty = true;
  }
  return box;
}

void PorosityTransferGrid::allocate_cells(const SphereBox& box) {
  if (box.empty) return;
  std::int64_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = floor_div(box.first[a], n_);
    hi[a] = floor_div(box.last[a], n_);
    if (periodic_[a] && hi[a] - lo[a] >= cells_[a]) hi[a] = lo[a] + cells_[a] - 1;
  }
  for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) {
        const int ci = int(periodic_[0] ? wrap(i, cells_[0]) : i);
        const int cj = int(periodic_[1] ? wrap(j, cells_[1]) : j);
        const int ck = int(periodic_[2] ? wrap(k, cells_[2]) : k);
        const std::size_t cell = cell_id(ci, cj, ck);
        std::int32_t& block = block_of_cell_[cell];
        if (block >= 0) continue;
        block = static_cast<std::int32_t>(touched_.size());
        touched_.push_back(cell);
        const std::size_t needed = touched_.size() * words_per_cell_;
        if (pool_.size() < needed) pool_.resize(std::max(needed, 2 * pool_.size()), 0);
      }
}

template <bool atomic>
void PorosityTransferGrid::mark_run(std::int64_t gx0, std::int64_t gx1, int cy, int sy, int cz, int sz) {
  // gx0..gx1: global sub-cell indices along x (unwrapped on a periodic axis).
  std::int64_t g = gx0;
  while (g <= gx1) {
    const std::int64_t cx_unwrapped = floor_div(g, n_);
    const std::int64_t end = std::min(gx1, (cx_unwrapped + 1) * n_ - 1);
    const int cx = static_cast<int>(periodic_[0] ? wrap(cx_unwrapped, cells_[0]) : cx_unwrapped);
    set_bits<atomic>(row_bits(cell_id(cx, cy, cz), sy, sz), int(g - cx_unwrapped * n_),
                     int(end - cx_unwrapped * n_));
    g = end + 1;
  }
}

template <bool atomic>
void PorosityTransferGrid::mark_sphere(const SphereBox& box) {
  if (box.empty) return;
  const std::int64_t total[3] = {std::int64_t(cells_[0]) * n_, std::int64_t(cells_[1]) * n_,
                                 std::int64_t(cells_[2]) * n_};
  const Vec3& c = box.centre;
  const double r2 = box.radius * box.radius;
  const double inverse_sub_x = 1.0 / sub_[0];
  for (std::int64_t gz = box.first[2]; gz <= box.last[2]; ++gz) {
    const double dz = lo_[2] + (gz + 0.5) * sub_[2] - c[2];
    const std::int64_t wz = periodic_[2] ? wrap(gz, total[2]) : gz;
    const int cz = int(wz / n_), sz = int(wz % n_);
    for (std::int64_t gy = box.first[1]; gy <= box.last[1]; ++gy) {
      const double dy = lo_[1] + (gy + 0.5) * sub_[1] - c[1];
      const double chord2 = r2 - dy * dy - dz * dz;
      if (chord2 < 0.0) continue;
      const double half = std::sqrt(chord2);
      std::int64_t x0 = ceil_to_int((c[0] - half - lo_[0]) * inverse_sub_x - 0.5);
      std::int64_t x1 = floor_to_int((c[0] + half - lo_[0]) * inverse_sub_x - 0.5);
      if (periodic_[0]) {
        x1 = std::min(x1, x0 + total[0] - 1);
      } else {
        x0 = std::max<std::int64_t>(x0, 0);
        x1 = std::min<std::int64_t>(x1, total[0] - 1);
      }
      if (x0 > x1) continue;
      const std::int64_t wy = periodic_[1] ? wrap(gy, total[1]) : gy;
      mark_run<atomic>(x0, x1, int(wy / n_), int(wy % n_), cz, sz);
    }
  }
}

void PorosityTransferGrid::compute(std::span<const Vec3> centres, std::span<const double> radii,
                                   std::vector<double>& fluid_fraction) {
  if (centres.size() != radii.size()) throw std::logic_error("PorosityTransferGrid: centres and radii differ in size");
  // Reset the bitmaps of the previous call.
  std::fill(pool_.begin(), pool_.begin() + std::ptrdiff_t(touched_.size() * words_per_cell_), 0ull);
  for (std::size_t cell : touched_) block_of_cell_[cell] = -1;
  touched_.clear();

  // Serial: bounding boxes and the bitmaps of every cell they cover.
  const std::size_t count = centres.size();
  boxes_.resize(count);
  for (std::size_t p = 0; p < count; ++p) {
    boxes_[p] = sphere_box(centres[p], radii[p]);
    allocate_cells(boxes_[p]);
  }
  // Parallel: mark the sub-cells (OR is order-independent).
  const auto n = static_cast<std::int64_t>(count);
  if (count >= 512 && omp_get_max_threads() > 1) {
#pragma omp parallel for schedule(dynamic, 64)
    for (std::int64_t p = 0; p < n; ++p) mark_sphere<true>(boxes_[p]);
  } else {
    for (std::int64_t p = 0; p < n; ++p) mark_sphere<false>(boxes_[p]);
  }

  std::fill(marked_.begin(), marked_.end(), 0u);
  const auto touched = static_cast<std::int64_t>(touched_.size());
#pragma omp parallel for schedule(static) if (touched > 16)
  for (std::int64_t t = 0; t < touched; ++t) {
    const std::size_t cell = touched_[t];
    const std::uint64_t* bits = pool_.data() + std::size_t(block_of_cell_[cell]) * words_per_cell_;
    std::uint32_t marked = 0;
    for (std::size_t w = 0; w < words_per_cell_; ++w) marked += static_cast<std::uint32_t>(bit_count(bits[w]));
    marked_[cell] = marked;
  }
  const double per_cell = double(n_) * n_ * n_;
  fluid_fraction.resize(cell_count());
  for (std::size_t cell = 0; cell < cell_count(); ++cell) fluid_fraction[cell] = 1.0 - marked_[cell] / per_cell;
}

}  // namespace laden::coupling
