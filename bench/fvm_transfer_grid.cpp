// Cost of the transfer-grid porosity (paper, section "Mesh-based model") for
// the paper's porous block: 21 x 21 x 10 = 4410 spheres of d = 4 mm, 5.33 mm
// apart, on the 7 x 7 x 16 grid of the 0.11193 x 0.11193 x 0.256 m box, with
// 40^3 sub-cells per cell (fvm.subcells). The block is moved a little each
// repetition so the cost includes spheres crossing cell faces. The smoothed
// mapping (hat kernel of half-width one cell, fvm.porosity.mapping = "smoothed")
// is timed on the same moves.
#include <chrono>
#include <cstdio>
#include <numbers>
#include <vector>

#include "porosity_smoothed_kernel.hpp"
#include "porosity_transfer_grid.hpp"

int main() {
  using namespace laden;
  const Vec3 hi{0.11193, 0.11193, 0.256};
  coupling::PorosityTransferGrid grid(Vec3{}, hi, {7, 7, 16}, {true, true, false}, 40);
  const double spacing = 0.00533, x0 = 0.5 * (0.11193 - 20 * spacing);
  std::vector<Vec3> base;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i) base.push_back({x0 + i * spacing, x0 + j * spacing, 0.1 + k * spacing});
  const std::vector<double> radii(base.size(), 0.002);
  std::vector<double> eps;
  grid.compute(base, radii, eps);
  const int repeats = 200;
  std::vector<Vec3> moved = base;
  double sum_eps = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t p = 0; p < base.size(); ++p) moved[p] = base[p] + Vec3{0.0, 0.0, -1e-4 * r};
    grid.compute(moved, radii, eps);
    sum_eps += eps[grid.cell_id(3, 3, 7)];
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::uint64_t marked = 0;
  for (auto m : grid.marked()) marked += m;
  const double exact = base.size() * 4.0 / 3.0 * std::numbers::pi * 0.002 * 0.002 * 0.002;
  std::printf("transfer grid: %zu spheres, 7 x 7 x 16 cells x 40^3 sub-cells: %.3f ms per porosity update "
              "(%.3g sphere updates/s), solid volume error %.2e (check %.3f)\n",
              base.size(), 1e3 * seconds / repeats, base.size() * repeats / seconds,
              marked * grid.subcell_volume() / exact - 1.0, sum_eps / repeats);

  coupling::PorositySmoothedKernel kernel(Vec3{}, hi, {7, 7, 16}, {true, true, false},
                                          Vec3{hi.x / 7, hi.y / 7, hi.z / 16});
  double smoothed_eps = 0.0;
  const auto kernel_start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t p = 0; p < base.size(); ++p) moved[p] = base[p] + Vec3{0.0, 0.0, -1e-4 * r};
    kernel.compute(moved, radii, eps);
    smoothed_eps += eps[kernel.cell_id(3, 3, 7)];
  }
  const double kernel_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - kernel_start).count();
  double solid = 0.0;
  for (double e : eps) solid += 1.0 - e;
  std::printf("smoothed kernel: %.3f ms per porosity update, solid volume error %.2e (check %.3f)\n",
              1e3 * kernel_seconds / repeats, solid * kernel.cell_volume() / exact - 1.0, smoothed_eps / repeats);
  return 0;
}
