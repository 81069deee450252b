#include "sph_wall_kernel_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace laden::coupling {

double cubic_spline_wall_fraction(double psi) {
  if (psi <= 0.0) return 0.5;
  if (psi <= 1.0) {
    const double p2 = psi * psi, p3 = p2 * psi, p5 = p3 * p2, p6 = p3 * p3;
    return -(3.0 * p6 - 9.0 * p5 + 20.0 * p3 - 42.0 * psi - 30.0) / 60.0;
  }
  if (psi <= 2.0) {
    const double p2 = psi * psi, p3 = p2 * psi, p4 = p2 * p2, p5 = p4 * psi, p6 = p3 * p3;
    return (p6 - 9.0 * p5 + 30.0 * p4 - 40.0 * p3 + 48.0 * psi + 28.0) / 60.0;
  }
  return 1.0;
}

namespace {

// Integral of W over the slab at height z above the point (|z| < R): the
// plane z = const cut through the support.
template <class K>
double slice_integral(const K& kernel, double z, int dimension) {
  const double R = kernel.support();
  const int n = 400;
  double sum = 0.0;
  if (dimension == 3) {  // 2 pi int_{|z|}^{R} W(r) r dr
    const double a = std::abs(z), dr = (R - a) / n;
    for (int j = 0; j < n; ++j) {
      const double r = a + (j + 0.5) * dr;
      sum += kernel.value(r) * r * dr;
    }
    return 2.0 * std::numbers::pi * sum;
  }
  const double half = std::sqrt(std::max(0.0, R * R - z * z)), dx = half / n;  // 2 int_0^half W dx
  for (int j = 0; j < n; ++j) sum += kernel.value(std::hypot((j + 0.5) * dx, z)) * dx;
  return 2.0 * sum;
}

}  // namespace

WallKernelFraction::WallKernelFraction(const sph::Kernel& kernel, int dimension) {
  h_ = sph::kernel_smoothing_length(kernel);
  support_ = sph::kernel_support(kernel);
  polynomial_ = dimension == 3 && std::holds_alternative<sph::CubicSpline>(kernel);
  if (polynomial_) return;
  // Gamma(y) = 1 - int_y^R slice(z) dz, tabulated.
  const int slices = 800, points = 201;
  std::vector<double> tail(slices + 1, 0.0);  // int from z_k to R
  const double dz = support_ / slices;
  std::vector<double> slice(slices);
  std::visit([&](const auto& k) {
    for (int s = 0; s < slices; ++s) slice[s] = slice_integral(k, (s + 0.5) * dz, dimension);
  }, kernel);
  for (int s = slices - 1; s >= 0; --s) tail[s] = tail[s + 1] + slice[s] * dz;
  const double total = 2.0 * tail[0];  // normalisation as the quadrature sees it
  table_.resize(points);
  for (int k = 0; k < points; ++k) {
    const double y = support_ * k / (points - 1);
    const double s = y / dz;
    const int i = std::min(slices - 1, static_cast<int>(s));
    const double f = s - i;
    const double above = (1.0 - f) * tail[i] + f * tail[i + 1];
    table_[k] = 1.0 - above / total;
  }
}

double WallKernelFraction::at(double distance) const {
  const double y = std::max(0.0, distance);
  if (polynomial_) return cubic_spline_wall_fraction(y / h_);
  if (y >= support_) return 1.0;
  const double s = y / support_ * (table_.size() - 1);
  const auto i = std::min(table_.size() - 2, static_cast<std::size_t>(s));
  const double f = s - i;
  return (1.0 - f) * table_[i] + f * table_[i + 1];
}

}  // namespace laden::coupling
