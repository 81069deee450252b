// Uniform cell list with periodic wrap: the one neighbour-search service that
// DEM-DEM, SPH-SPH, SPH-solid and solid-cell relations all use.
// Points are binned into cells of at least the requested cutoff; queries visit
// the 27 (or 9 in 2D) surrounding cells and hand back minimum-image offsets.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "domain.hpp"

namespace laden {

class CellList {
 public:
  // cutoff: the largest query radius that will be asked. Throws InputError when
  // a periodic axis is shorter than two cutoffs.
  CellList(const Domain& domain, double cutoff);

  // Bins points (owned and halo alike). Points outside a non-periodic side are
  // clamped into the edge cell; callers check domain.inside() themselves.
  void build(std::span<const Vec3> points);

  // Calls f(j, d, r2) for every binned point j with |d| < radius, where
  // d = point - x_j under the minimum image. Includes j == the point itself if
  // it was binned. radius must not exceed the cutoff.
  template <class F>
  void for_each_near(const Vec3& point, double radius, F&& f) const {
    const double r2max = radius * radius;
    int c[3];
    cell_coords(point, c);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      if (count_[a] == 1) { lo[a] = hi[a] = 0; continue; }
      if (periodic_[a] && count_[a] < 3) { lo[a] = 0; hi[a] = count_[a] - 1; continue; }
      lo[a] = c[a] - 1;
      hi[a] = c[a] + 1;
      if (!periodic_[a]) {
        if (lo[a] < 0) lo[a] = 0;
        if (hi[a] >= count_[a]) hi[a] = count_[a] - 1;
      }
    }
    for (int iz = lo[2]; iz <= hi[2]; ++iz) {
      const int cz = wrap_index(iz, 2);
      for (int iy = lo[1]; iy <= hi[1]; ++iy) {
        const int cy = wrap_index(iy, 1);
        for (int ix = lo[0]; ix <= hi[0]; ++ix) {
          const int cx = wrap_index(ix, 0);
          const std::size_t cell = (static_cast<std::size_t>(cz) * count_[1] + cy) * count_[0] + cx;
          for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) {
            const std::uint32_t j = order_[k];
            const Vec3 d = domain_.minimum_image(point - points_[j]);
            const double r2 = norm2(d);
            if (r2 < r2max) f(j, d, r2);
          }
        }
      }
    }
  }

  // Calls f(first, last, shift) for every cell within `radius` of the
  // point's cell along each axis (ceil(radius / cell size) cells each way),
  // each once: [first, last) is its range in order(), and shift the periodic
  // offset that brings its points next to the point (x_j + shift). Returns
  // false, calling nothing, when a periodic axis has too few cells for the
  // stencil to visit each cell once (use for_each_near then).
  bool cell_stencil_fits(double radius) const {
    for (int a = 0; a < 3; ++a)
      if (periodic_[a] && 2 * stencil_reach(radius, a) + 1 > count_[a]) return false;
    return true;
  }
  template <class F>
  bool for_each_cell_near(const Vec3& point, double radius, F&& f) const {
    if (!cell_stencil_fits(radius)) return false;
    int c[3], reach[3];
    cell_coords(point, c);
    for (int a = 0; a < 3; ++a) reach[a] = stencil_reach(radius, a);
    int lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = c[a] - reach[a];
      hi[a] = c[a] + reach[a];
      if (!periodic_[a]) {
        lo[a] = std::max(lo[a], 0);
        hi[a] = std::min(hi[a], count_[a] - 1);
      }
    }
    const Vec3 length = domain_.length();
    for (int iz = lo[2]; iz <= hi[2]; ++iz) {
      const int cz = wrap_index(iz, 2);
      const double sz = iz < 0 ? -length.z : (iz >= count_[2] ? length.z : 0.0);
      for (int iy = lo[1]; iy <= hi[1]; ++iy) {
        const int cy = wrap_index(iy, 1);
        const double sy = iy < 0 ? -length.y : (iy >= count_[1] ? length.y : 0.0);
        for (int ix = lo[0]; ix <= hi[0]; ++ix) {
          const int cx = wrap_index(ix, 0);
          const double sx = ix < 0 ? -length.x : (ix >= count_[0] ? length.x : 0.0);
          const std::size_t cell = (static_cast<std::size_t>(cz) * count_[1] + cy) * count_[0] + cx;
          f(start_[cell], start_[cell + 1], Vec3{sx, sy, sz});
        }
      }
    }
    return true;
  }

  const Domain& domain() const { return domain_; }
  double cutoff() const { return cutoff_; }
  std::array<int, 3> counts() const { return {count_[0], count_[1], count_[2]}; }
  // Points in cell order: iterating this gives memory-local traversal.
  std::span<const std::uint32_t> order() const { return order_; }
  // The binned points' coordinates in cell order: x[k] is that of order()[k].
  struct OrderedCoordinates {
    std::vector<double> x, y, z;
  };
  OrderedCoordinates ordered_coordinates() const;
  std::size_t cell_of(const Vec3& x) const;

 private:
  void cell_coords(const Vec3& x, int c[3]) const;
  // Cells each way along an axis that hold every point within radius.
  int stencil_reach(double radius, int axis) const {
    return count_[axis] == 1 ? 0 : static_cast<int>(std::ceil(radius * inverse_size_[axis] * (1.0 + 1e-12)));
  }
  int wrap_index(int i, int axis) const {
    if (i < 0) return i + count_[axis];
    if (i >= count_[axis]) return i - count_[axis];
    return i;
  }

  Domain domain_;
  double cutoff_;
  int count_[3];
  double inverse_size_[3];
  bool periodic_[3];
  std::span<const Vec3> points_;
  std::vector<std::uint32_t> start_;  // size cells+1
  std::vector<std::uint32_t> order_;  // point indices sorted by cell
  std::vector<std::uint32_t> cell_index_;
};

}  // namespace laden
