// The Domain's box reduced to what the DEM hot loops need, precomputed per
// axis: wrap into [lo, hi) and minimum image on periodic axes, and an
// inside-or-finite test that is false for NaN. Same arithmetic as
// Domain::wrap / Domain::minimum_image for moves shorter than a box length.
#pragma once
#include <limits>

#include "domain.hpp"

namespace laden::dem {

struct PeriodicBox {
  bool periodic[3] = {false, false, false};
  bool any_periodic = false;
  double lo[3] = {}, hi[3] = {}, length[3] = {}, half_length[3] = {};
  double inside_lo[3] = {}, inside_hi[3] = {};  // +-inf on periodic or unused axes

  explicit PeriodicBox(const Domain& d) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      periodic[a] = d.periodic[a];
      any_periodic = any_periodic || periodic[a];
      lo[a] = d.lo[a];
      hi[a] = d.hi[a];
      length[a] = d.hi[a] - d.lo[a];
      half_length[a] = 0.5 * length[a];
      const bool checked = !periodic[a] && a < d.dimension;
      inside_lo[a] = checked ? d.lo[a] : -inf;
      inside_hi[a] = checked ? d.hi[a] : inf;
    }
  }

  [[gnu::always_inline]] Vec3 wrap(Vec3 x) const {
    wrap_axis(x.x, 0);
    wrap_axis(x.y, 1);
    wrap_axis(x.z, 2);
    return x;
  }
  [[gnu::always_inline]] Vec3 minimum_image(Vec3 d) const {
    image_axis(d.x, 0);
    image_axis(d.y, 1);
    image_axis(d.z, 2);
    return d;
  }
  // False outside a non-periodic side and for non-finite coordinates.
  [[gnu::always_inline]] bool inside(const Vec3& x) const {
    return (x.x >= inside_lo[0]) & (x.x <= inside_hi[0]) & (x.y >= inside_lo[1]) & (x.y <= inside_hi[1]) &
           (x.z >= inside_lo[2]) & (x.z <= inside_hi[2]) & (x.x == x.x) & (x.y == x.y) & (x.z == x.z);
  }

 private:
  [[gnu::always_inline]] void wrap_axis(double& x, int a) const {
    if (!periodic[a]) return;
    if (x >= hi[a]) {
      x -= length[a];
      if (x >= hi[a]) x = lo[a];  // rounding guard
    } else if (x < lo[a]) {
      x += length[a];
      if (x >= hi[a]) x = lo[a];
    }
  }
  [[gnu::always_inline]] void image_axis(double& d, int a) const {
    if (!periodic[a]) return;
    if (d > half_length[a]) d -= length[a];
    else if (d < -half_length[a]) d += length[a];
  }
};

}  // namespace laden::dem
