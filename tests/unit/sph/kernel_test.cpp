#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "errors.hpp"
#include "kernel.hpp"
#include "pair_lanes.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

// Integral of W over the plane (2D) or space (3D) by the radial rule.
double integral(const Kernel& kernel, int dimension) {
  const double R = kernel_support(kernel);
  const int n = 20000;
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double r = (i + 0.5) * R / n;
    const double w = std::visit([&](const auto& k) { return k.value(r); }, kernel);
    sum += w * (dimension == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r) * R / n;
  }
  return sum;
}

}  // namespace

TEST(Kernels, NormalisedIn2DAnd3D) {
  for (const auto& name : kernel_names())
    for (int dim : {2, 3}) {
      const Kernel k = make_kernel(name, 0.013, dim);
      EXPECT_NEAR(integral(k, dim), 1.0, 1e-6) << name << " " << dim << "D";
    }
}

TEST(Kernels, GradientMatchesFiniteDifference) {
  for (const auto& name : kernel_names()) {
    const Kernel kernel = make_kernel(name, 1.0, 3);
    std::visit(
        [&](const auto& k) {
          for (double r = 0.05; r < k.support(); r += 0.0731) {
            const double e = 1e-6;
            const double dWdr = (k.value(r + e) - k.value(r - e)) / (2 * e);
            EXPECT_NEAR(k.gradient_over_r(r) * r, dWdr, 1e-6 * std::abs(k.alpha)) << name << " r=" << r;
          }
          EXPECT_TRUE(std::isfinite(k.gradient_over_r(0.0))) << name;
          EXPECT_EQ(k.value(k.support() * 1.0001), 0.0);
        },
        kernel);
  }
}

TEST(Kernels, CubicSplineIsThePapersEquation) {
  // eq:KernelSpline: alpha_D = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D; W(0) = alpha_D.
  const double h = 0.24e-3;
  const auto k2 = std::get<CubicSpline>(make_kernel("cubic_spline", h, 2));
  EXPECT_DOUBLE_EQ(k2.value(0.0), 10.0 / (7.0 * std::numbers::pi * h * h));
  const auto k3 = std::get<CubicSpline>(make_kernel("cubic_spline", h, 3));
  EXPECT_NEAR(k3.value(1.5 * h), 1.0 / (std::numbers::pi * h * h * h) * 0.25 * 0.125, 1e-9 * k3.alpha);
  EXPECT_DOUBLE_EQ(kernel_support(make_kernel("quintic_spline", h, 2)), 3.0 * h);
}

TEST(Kernels, UnknownNameListsTheValidOnes) {
  try {
    make_kernel("gaussian", 1.0, 2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("gaussian"), std::string::npos);
    for (const auto& name : kernel_names()) EXPECT_NE(message.find(name), std::string::npos) << message;
  }
}

TEST(Kernels, PackedValueMatchesTheScalarValue) {
  const double h = 0.008;
  for (const auto& name : kernel_names())
    for (int dimension : {2, 3}) {
      const Kernel kernel = make_kernel(name, h, dimension);
      std::visit(
          [&](const auto& k) {
            for (double r = 0.0; r < k.support() + 2e-3; r += 1.7e-4) {
              const lanes2::Pack pair{lanes2::Real{r, 0.5 * r}};  // the two SSE2 lanes of pair_lanes.hpp
              const lanes2::Real packed = k.packed_value(pair).v;
              for (int j = 0; j < lanes2::width; ++j)
                EXPECT_NEAR(packed[j], k.value(pair.v[j]), 1e-12 * k.value(0.0)) << name << " r = " << pair.v[j];
              EXPECT_NEAR(k.packed_value(r), k.value(r), 1e-12 * k.value(0.0)) << name << " r = " << r;
            }
          },
          kernel);
    }
}
