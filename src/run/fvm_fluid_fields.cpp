#include "fvm_fluid_fields.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "fvm_dem_slab.hpp"

namespace laden::run {

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();

// The two cell-centre layers around x along one axis and the weight of the upper one.
struct Bracket {
  int lower = 0, upper = 0;
  double weight = 0.0;
};

Bracket bracket(const fvm::Grid& grid, int axis, double x) {
  const int n = grid.n(axis);
  double s = (x - grid.lo()[axis]) / grid.h(axis) - 0.5;  // in cell-centre units
  Bracket b;
  if (grid.periodic(axis)) {
    s -= n * std::floor(s / n);
    b.lower = std::min(static_cast<int>(std::floor(s)), n - 1);
    b.weight = s - b.lower;
    b.upper = (b.lower + 1) % n;
    return b;
  }
  s = std::clamp(s, 0.0, double(n - 1));
  b.lower = std::min(static_cast<int>(std::floor(s)), std::max(n - 2, 0));
  b.upper = std::min(b.lower + 1, n - 1);
  b.weight = b.upper == b.lower ? 0.0 : s - b.lower;
  return b;
}

template <class CellValue>
double trilinear(const fvm::Grid& grid, const Vec3& x, CellValue value) {
  const Bracket bx = bracket(grid, 0, x.x), by = bracket(grid, 1, x.y), bz = bracket(grid, 2, x.z);
  double sum = 0.0;
  for (int c = 0; c < 8; ++c) {
    const bool hx = c & 1, hy = c & 2, hz = c & 4;
    const double w = (hx ? bx.weight : 1.0 - bx.weight) * (hy ? by.weight : 1.0 - by.weight) *
                     (hz ? bz.weight : 1.0 - bz.weight);
    if (w == 0.0) continue;
    sum += w * value(hx ? bx.upper : bx.lower, hy ? by.upper : by.lower, hz ? bz.upper : bz.lower);
  }
  return sum;
}

}  // namespace

FluidPointValues FvmFluidFields::at(const Vec3& x) const {
  const fvm::Grid& grid = fluid_.grid();
  FluidPointValues v;
  v.velocity = fluid_.velocity_at(x, fvm::VelocitySampling::trilinear);
  v.pressure = trilinear(grid, x, [&](int i, int j, int k) { return fluid_.pressure(i, j, k); });
  v.fluid_fraction = trilinear(grid, x, [&](int i, int j, int k) { return fluid_.fluid_fraction(i, j, k); });
  v.density = not_a_number;
  return v;
}

FluidPlaneValues FvmFluidFields::plane_mean(int axis, double level, std::optional<double> thickness) const {
  FluidPlaneValues v;
  if (thickness) {
    v.velocity = fvm_slab_mean_velocity(fluid_, axis, level, *thickness);
    v.pressure = fvm_slab_mean_pressure(fluid_, axis, level, *thickness);
    v.fluid_fraction = fvm_slab_mean_fluid_fraction(fluid_, axis, level, *thickness);
  } else {
    v.velocity = fvm_plane_mean_velocity(fluid_, axis, level);
    v.pressure = fvm_plane_mean_pressure(fluid_, axis, level);
    v.fluid_fraction = fvm_plane_mean_fluid_fraction(fluid_, axis, level);
  }
  return v;
}

FluidBoxValues FvmFluidFields::box_mean(const Vec3& lo, const Vec3& hi) const {
  const fvm::Grid& grid = fluid_.grid();
  // Overlap lengths of each cell layer with the box, per axis.
  std::array<std::vector<double>, 3> overlap;
  for (int a = 0; a < 3; ++a) {
    overlap[a].resize(grid.n(a));
    for (int c = 0; c < grid.n(a); ++c) {
      const double c0 = grid.lo()[a] + c * grid.h(a);
      overlap[a][c] = std::max(0.0, std::min(hi[a], c0 + grid.h(a)) - std::max(lo[a], c0));
    }
  }
  double volume = 0.0, eps = 0.0;
  Vec3 superficial;
  for (int k = 0; k < grid.n(2); ++k) {
    if (overlap[2][k] == 0.0) continue;
    for (int j = 0; j < grid.n(1); ++j) {
      if (overlap[1][j] == 0.0) continue;
      for (int i = 0; i < grid.n(0); ++i) {
        const double w = overlap[0][i] * overlap[1][j] * overlap[2][k];
        if (w == 0.0) continue;
        const double e = fluid_.fluid_fraction(i, j, k);
        volume += w;
        eps += w * e;
        superficial += (w * e) * fluid_.cell_velocity(i, j, k);
      }
    }
  }
  return box_values_from_sums(volume, eps, superficial);
}

double FvmFluidFields::extent(int, bool) const {
  throw std::logic_error("FvmFluidFields::extent: the FVM grid is full of fluid (no free surface)");
}

Vec3 FvmFluidFields::gradient_steps() const {
  const fvm::Grid& grid = fluid_.grid();
  return {grid.h(0), grid.h(1), grid.h(2)};
}

}  // namespace laden::run
