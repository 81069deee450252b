// Gamma_a of eq:fluid-fraction-boundary (Kulasegaram et al. 2004, as modified
// by Sun et al. 2013): the part of a kernel's support that lies inside the
// domain for a point at normal distance y from a plane wall,
//   Gamma(y) = integral of W over the half-space on the domain side.
// For the cubic spline in 3D this is the paper's polynomial in psi = y/h;
// for another kernel or 2D the same integral is tabulated numerically at
// construction. Gamma = 1/2 on the wall and 1 beyond the support.
#pragma once
#include <vector>

#include "kernel.hpp"

namespace laden::coupling {

// The paper's piecewise polynomial (cubic spline, 3D).
double cubic_spline_wall_fraction(double psi);

class WallKernelFraction {
 public:
  WallKernelFraction(const sph::Kernel& kernel, int dimension);
  // distance: normal distance from the wall, m; < 0 counts as 0.
  double at(double distance) const;
  double reach() const { return support_; }

 private:
  bool polynomial_ = false;
  double h_ = 1.0, support_ = 2.0;
  std::vector<double> table_;  // Gamma at y = k * support / (size - 1)
};

}  // namespace laden::coupling
