// Smoothing kernels W(r, h) with compact support, chosen by name from a
// registry. Each kernel is a small value type whose evaluation inlines into the
// pair loops; the loops are instantiated once per kernel through std::visit.
//   cubic_spline    Monaghan & Lattanzio 1985, the paper's eq:KernelSpline, support 2h
//   quintic_spline  Morris, Fox & Zhu 1997 (J. Comput. Phys. 136), support 3h
//   wendland_c2     Wendland 1995, Dehnen & Aly 2012 normalisation, support 2h
// F(r) = (dW/dr) / r is what the pair terms need: grad_a W_ab = F(r_ab) r_ab.
// gradient_over_r(r, inverse_r) is the same F without branches or divisions
// (both pieces computed, one selected; 1/r given by the caller), written once
// for double (simd_pack.hpp) and for the lane packs (pair_lanes_pack.hpp): the fluid pair
// loop, where a branch per pair mispredicts and the division unit is the
// bottleneck. inverse_r only matters where a piece divides by q, i.e. r >= h,
// so a caller may pass any finite value for r near 0.
#pragma once
#include <string>
#include <variant>
#include <vector>

#include "simd_pack.hpp"

namespace laden::sph {

struct CubicSpline {
  double h = 1.0, alpha = 0.0;  // alpha_D of eq:KernelSpline
  CubicSpline(double h_, int dimension);
  static constexpr double support_factor = 2.0;
  double support() const { return support_factor * h; }
  double value(double r) const {
    const double q = r / h;
    if (q < 1.0) return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) { const double s = 2.0 - q; return alpha * 0.25 * s * s * s; }
    return 0.0;
  }
  double gradient_over_r(double r) const {
    const double q = r / h;
    const double c = alpha / (h * h);
    if (q < 1.0) return c * (-3.0 + 2.25 * q);
    if (q < 2.0) { const double s = 2.0 - q; return -c * 0.75 * s * s / q; }
    return 0.0;
  }
  // W for a pack of distances (r * (1/h): may differ from value() by one rounding).
  template <class T>
  T packed_value(T r) const {
    const T q = r * (1.0 / h);
    const T s = pack_max(2.0 - q, 0.0);  // 0 beyond the support
    const T inner = alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    return pack_select(q < 1.0, inner, (0.25 * alpha) * s * s * s);
  }
  template <class T>
  T gradient_over_r(T r, T inverse_r) const {
    const double inverse_h = 1.0 / h;
    const double c = alpha * inverse_h * inverse_h;
    const T q = r * inverse_h;
    const T s = pack_max(2.0 - q, 0.0);                   // 0 beyond the support
    const T outer = (-0.75 * c * h) * s * s * inverse_r;  // s^2 / q = h s^2 / r
    const T inner = c * (2.25 * q - 3.0);
    return pack_select(q < 1.0, inner, outer);
  }
};

struct QuinticSpline {
  double h = 1.0, alpha = 0.0;
  QuinticSpline(double h_, int dimension);
  static constexpr double support_factor = 3.0;
  double support() const { return support_factor * h; }
  double value(double r) const {
    const double q = r / h;
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q, b = 2.0 - q, c = 1.0 - q;
    double w = a * a * a * a * a;
    if (q < 2.0) w -= 6.0 * b * b * b * b * b;
    if (q < 1.0) w += 15.0 * c * c * c * c * c;
    return alpha * w;
  }
  double gradient_over_r(double r) const {
    const double q = r / h;
    const double k = -5.0 * alpha / (h * h);
    if (q < 1.0) return k * (24.0 - 24.0 * q * q + 10.0 * q * q * q);  // expanded: finite at q = 0
    if (q >= 3.0) return 0.0;
    const double a = 3.0 - q, b = 2.0 - q;
    double g = a * a * a * a;
    if (q < 2.0) g -= 6.0 * b * b * b * b;
    return k * g / q;
  }
  template <class T>
  T packed_value(T r) const {
    const T q = r * (1.0 / h);
    const T a = pack_max(3.0 - q, 0.0), b = pack_max(2.0 - q, 0.0), c = pack_max(1.0 - q, 0.0);
    const T a2 = a * a, b2 = b * b, c2 = c * c;
    return alpha * (a2 * a2 * a - 6.0 * (b2 * b2 * b) + 15.0 * (c2 * c2 * c));
  }
  template <class T>
  T gradient_over_r(T r, T inverse_r) const {
    const double inverse_h = 1.0 / h;
    const double k = -5.0 * alpha * inverse_h * inverse_h;
    const T q = r * inverse_h;
    const T a = pack_max(3.0 - q, 0.0), b = pack_max(2.0 - q, 0.0);  // 0 beyond their reach
    const T a2 = a * a, b2 = b * b;
    const T outer = (a2 * a2 - 6.0 * (b2 * b2)) * h * inverse_r;
    const T inner = 24.0 - 24.0 * q * q + 10.0 * q * q * q;
    return k * pack_select(q < 1.0, inner, outer);
  }
};

struct WendlandC2 {
  double h = 1.0, alpha = 0.0;
  WendlandC2(double h_, int dimension);
  static constexpr double support_factor = 2.0;
  double support() const { return support_factor * h; }
  double value(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return alpha * s * s * s * s * (2.0 * q + 1.0);
  }
  double gradient_over_r(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * alpha / (h * h) * s * s * s;
  }
  template <class T>
  T packed_value(T r) const {
    const T q = r * (1.0 / h);
    const T s = pack_max(1.0 - 0.5 * q, 0.0);  // 0 beyond the support
    const T s2 = s * s;
    return alpha * (s2 * s2) * (2.0 * q + 1.0);
  }
  template <class T>
  T gradient_over_r(T r, T /*inverse_r*/) const {
    const double inverse_h = 1.0 / h;
    const T q = r * inverse_h;
    const T s = pack_max(1.0 - 0.5 * q, 0.0);  // 0 beyond the support
    return (-5.0 * alpha * inverse_h * inverse_h) * s * s * s;
  }
};

using Kernel = std::variant<CubicSpline, QuinticSpline, WendlandC2>;

// Registry: the kernel names in the order they are listed in messages.
const std::vector<std::string>& kernel_names();
// Throws InputError naming the valid kernels for an unknown name; dimension 2 or 3.
Kernel make_kernel(const std::string& name, double smoothing_length, int dimension);
std::string kernel_name(const Kernel& kernel);
double kernel_support(const Kernel& kernel);
double kernel_smoothing_length(const Kernel& kernel);

}  // namespace laden::sph
