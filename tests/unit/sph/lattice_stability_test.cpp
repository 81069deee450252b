// Why water at rest started on the simple cubic lattice drifts (docs/sph.md,
// "Water at rest"). With the densities unchanged by a transverse displacement,
// the symmetric pressure term of eq:momentum-SPH under a uniform pressure p
// acts on the positions as the pair potential 2 p V W(r_ab). Its dynamical
// matrix on the infinite lattice of unit spacing,
//   D(k) = sum_b (1 - cos k.r_b) Hess W(r_b),  Hess W = F I + (dF/dr) r r^T / r,
// F = W'(r)/r, tends for long waves to the continuum values: k^2 int W = k^2
// for a longitudinal wave and 0 for a transverse one (int x^2 d^2W/dz^2 = 0 by
// parts). The transverse value of the lattice is a discreteness effect whose
// sign decides stability; for Wendland C2 it is negative at h <= 1.5 dx (a
// saddle: the lattice's columns slide) and positive at h = 2 dx.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel.hpp"

namespace laden::sph {
namespace {

struct LongWave {
  double longitudinal, transverse;  // D / k^2 for k along x: D_xx and D_zz
};

LongWave long_wave_stiffness(double h_over_dx) {
  const WendlandC2 kernel(h_over_dx, 3);
  const double k = 0.02, step = 1e-6;
  LongWave s{0.0, 0.0};
  const int n = static_cast<int>(std::ceil(kernel.support()));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int l = -n; l <= n; ++l) {
        const double r = std::sqrt(double(i * i + j * j + l * l));
        if (r == 0.0 || r >= kernel.support()) continue;
        const double F = kernel.gradient_over_r(r);
        const double dF = (kernel.gradient_over_r(r + step) - kernel.gradient_over_r(r - step)) / (2 * step);
        const double weight = 1.0 - std::cos(k * i);
        s.longitudinal += weight * (F + dF * i * i / r);
        s.transverse += weight * (F + dF * l * l / r);
      }
  s.longitudinal /= k * k;
  s.transverse /= k * k;
  return s;
}

TEST(LatticeStability, LongWavesOfTheCubicLatticeTendToTheContinuum) {
  for (const double h : {1.2, 1.3, 1.5, 2.0}) {
    const LongWave s = long_wave_stiffness(h);
    EXPECT_NEAR(s.longitudinal, 1.0, 0.07) << "h/dx = " << h;  // int W = 1
    EXPECT_LT(std::abs(s.transverse), 0.03) << "h/dx = " << h;  // continuum: 0
  }
}

TEST(LatticeStability, CubicLatticeIsASaddleForWendlandC2UpToOnePointFiveSpacings) {
  for (const double h : {1.2, 1.3, 1.5}) {
    const LongWave s = long_wave_stiffness(h);
    std::cout << "h/dx = " << h << ": transverse D/k^2 " << s.transverse << ", longitudinal " << s.longitudinal << "\n";
    EXPECT_LT(s.transverse, 0.0) << "h/dx = " << h;
  }
  EXPECT_GT(long_wave_stiffness(2.0).transverse, 0.0);
}

}  // namespace
}  // namespace laden::sph
