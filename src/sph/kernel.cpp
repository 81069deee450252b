#include "kernel.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::sph {

namespace {

double by_dimension(int dimension, double two_d, double three_d) {
  if (dimension == 2) return two_d;
  if (dimension == 3) return three_d;
  throw std::invalid_argument(fmt::format("SPH kernels: dimension {} is not 2 or 3", dimension));
}

constexpr double pi = std::numbers::pi;

}  // namespace

CubicSpline::CubicSpline(double h_, int dimension)
    : h(h_), alpha(by_dimension(dimension, 10.0 / (7.0 * pi * h_ * h_), 1.0 / (pi * h_ * h_ * h_))) {}

QuinticSpline::QuinticSpline(double h_, int dimension)
    : h(h_), alpha(by_dimension(dimension, 7.0 / (478.0 * pi * h_ * h_), 1.0 / (120.0 * pi * h_ * h_ * h_))) {}

WendlandC2::WendlandC2(double h_, int dimension)
    : h(h_), alpha(by_dimension(dimension, 7.0 / (4.0 * pi * h_ * h_), 21.0 / (16.0 * pi * h_ * h_ * h_))) {}

const std::vector<std::string>& kernel_names() {
  static const std::vector<std::string> names{"cubic_spline", "quintic_spline", "wendland_c2"};
  return names;
}

Kernel make_kernel(const std::string& name, double smoothing_length, int dimension) {
  if (name == "cubic_spline") return CubicSpline(smoothing_length, dimension);
  if (name == "quintic_spline") return QuinticSpline(smoothing_length, dimension);
  if (name == "wendland_c2") return WendlandC2(smoothing_length, dimension);
  std::string list;
  for (const auto& n : kernel_names()) list += (list.empty() ? "\"" : ", \"") + n + "\"";
  throw InputError(fmt::format("sph.kernel = \"{}\": unknown kernel; expected one of {}", name, list));
}

std::string kernel_name(const Kernel& kernel) {
  return kernel_names().at(kernel.index());
}

double kernel_support(const Kernel& kernel) {
  return std::visit([](const auto& k) { return k.support(); }, kernel);
}

double kernel_smoothing_length(const Kernel& kernel) {
  return std::visit([](const auto& k) { return k.h; }, kernel);
}

}  // namespace laden::sph
