// Transfer grid of the paper (sub-cells marked by their centres): volume of a
// sphere inside a cell, a sphere split across a face, periodic wrap, overlap.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>

#include "porosity_transfer_grid.hpp"

namespace laden::coupling {
namespace {

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

double solid_volume(const PorosityTransferGrid& grid, std::size_t cell) {
  return grid.marked()[cell] * grid.subcell_volume();
}

TEST(PorosityTransferGrid, SphereInsideOneCellGivesItsVolume) {
  // Paper's cells 0.0143 x 0.0143 x 0.0202 m, an 8 mm sphere, 40^3 sub-cells.
  PorosityTransferGrid grid(Vec3{}, Vec3{3 * 0.0143, 3 * 0.0143, 3 * 0.0202}, {3, 3, 3}, {false, false, false}, 40);
  const Vec3 centre{1.5 * 0.0143 + 1e-4, 1.5 * 0.0143 - 2e-4, 1.5 * 0.0202 + 3e-4};
  std::vector<Vec3> c{centre};
  std::vector<double> r{0.004}, eps;
  grid.compute(c, r, eps);
  const std::size_t middle = grid.cell_id(1, 1, 1);
  const double V = sphere_volume(0.004);
  const double error = std::abs(solid_volume(grid, middle) - V) / V;
  std::printf("sphere in one cell: relative volume error %.2e, eps %.6f\n", error, eps[middle]);
  // Sub-cell size 0.36 x 0.36 x 0.5 mm against r = 4 mm: a surface-counting error well below 1%.
  EXPECT_LT(error, 0.01);
  EXPECT_NEAR(eps[middle], 1.0 - V / (0.0143 * 0.0143 * 0.0202), 0.01 * V / (0.0143 * 0.0143 * 0.0202));
  for (std::size_t cell = 0; cell < eps.size(); ++cell) {
    if (cell != middle) {
      EXPECT_EQ(eps[cell], 1.0);
    }
  }
  // Finer sub-cells converge.
  PorosityTransferGrid fine(Vec3{}, Vec3{3 * 0.0143, 3 * 0.0143, 3 * 0.0202}, {3, 3, 3}, {false, false, false}, 120);
  fine.compute(c, r, eps);
  EXPECT_LT(std::abs(solid_volume(fine, middle) - V) / V, error + 1e-12);
}

TEST(PorosityTransferGrid, SphereAcrossAFaceIsSplitInProportion) {
  // Cells of 5 mm (sub-cells of 0.125 mm); a 4 mm sphere whose centre is
  // 1 mm right of the face x = 5 mm.
  PorosityTransferGrid grid(Vec3{}, Vec3{0.01, 0.005, 0.005}, {2, 1, 1}, {false, false, false}, 40);
  const double r = 0.002, offset = 0.001;
  std::vector<Vec3> c{{0.005 + offset, 0.0025 + 3e-5, 0.0025 - 4e-5}};
  std::vector<double> radii{r}, eps;
  grid.compute(c, radii, eps);
  // Cap of height r - offset on the left: pi h^2 (3 r - h) / 3.
  const double h = r - offset;
  const double cap = std::numbers::pi * h * h * (3 * r - h) / 3.0;
  const double V = sphere_volume(r);
  const double left = solid_volume(grid, 0), right = solid_volume(grid, 1);
  std::printf("split sphere: left %.4e (cap %.4e), right %.4e (rest %.4e), total error %.2e\n", left, cap, right,
              V - cap, (left + right - V) / V);
  EXPECT_NEAR(left / V, cap / V, 0.01);
  EXPECT_NEAR(right / V, (V - cap) / V, 0.01);
  EXPECT_NEAR((left + right) / V, 1.0, 0.01);
  // The proportion itself is what the paper's FVM result depends on.
  EXPECT_NEAR(left / (left + right), cap / V, 0.005);
}

TEST(PorosityTransferGrid, PeriodicWrapMatchesTheShiftedSphere) {
  // A sphere centred on the periodic corner, against the same sphere in the middle.
  const std::array<int, 3> cells{4, 4, 4};
  PorosityTransferGrid grid(Vec3{}, Vec3{0.04, 0.04, 0.04}, cells, {true, true, true}, 20);
  std::vector<double> radii{0.003}, eps_corner, eps_middle;
  std::vector<Vec3> corner{{0.0 + 1e-5, 0.04 - 2e-5, 0.0}}, middle{{0.02 + 1e-5, 0.02 - 2e-5, 0.02}};
  grid.compute(corner, radii, eps_corner);
  const auto corner_marked = grid.marked();
  grid.compute(middle, radii, eps_middle);
  const auto middle_marked = grid.marked();
  const auto total = [](const std::vector<std::uint32_t>& m) { return std::accumulate(m.begin(), m.end(), 0ull); };
  EXPECT_EQ(total(corner_marked), total(middle_marked));
  // The eight cells around the corner hold it all: (0|3, 0|3, 0|3).
  std::uint64_t around = 0;
  for (int k : {0, 3})
    for (int j : {0, 3})
      for (int i : {0, 3}) around += corner_marked[grid.cell_id(i, j, k)];
  EXPECT_EQ(around, total(corner_marked));
  EXPECT_NEAR(total(corner_marked) * grid.subcell_volume(), sphere_volume(0.003), 0.02 * sphere_volume(0.003));
  // A centre given outside the box (an unwrapped periodic image) is wrapped.
  std::vector<Vec3> image{{0.04 + 1e-5, -2e-5, 0.04}}, eps_image;
  std::vector<double> eps2;
  grid.compute(image, radii, eps2);
  EXPECT_EQ(grid.marked(), corner_marked);
}

TEST(PorosityTransferGrid, OverlapIsMarkedOnceAndWallsClip) {
  PorosityTransferGrid grid(Vec3{}, Vec3{0.01, 0.01, 0.01}, {1, 1, 1}, {false, false, false}, 40);
  std::vector<double> radii{0.002, 0.002}, eps;
  std::vector<Vec3> same{{0.005, 0.005, 0.005}, {0.005, 0.005, 0.005}};
  grid.compute(same, radii, eps);
  const auto twice = grid.marked()[0];
  std::vector<Vec3> one{{0.005, 0.005, 0.005}};
  std::vector<double> r1{0.002};
  grid.compute(one, r1, eps);
  EXPECT_EQ(twice, grid.marked()[0]);
  // Half a sphere on a bounded face is half inside.
  std::vector<Vec3> on_wall{{0.0, 0.005, 0.005}};
  grid.compute(on_wall, r1, eps);
  EXPECT_NEAR(grid.marked()[0] * grid.subcell_volume(), 0.5 * sphere_volume(0.002), 0.02 * sphere_volume(0.002));
}

TEST(PorosityTransferGrid, PorousBlockCost) {
  // The paper's block: 21 x 21 x 10 spheres of 4 mm, 5.33 mm apart, in the
  // 0.11193 x 0.11193 x 0.256 m box of 7 x 7 x 16 cells, 40^3 sub-cells each.
  PorosityTransferGrid grid(Vec3{}, Vec3{0.11193, 0.11193, 0.256}, {7, 7, 16}, {true, true, false}, 40);
  std::vector<Vec3> centres;
  const double spacing = 0.00533;
  const double x0 = 0.5 * (0.11193 - 20 * spacing);
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 21; ++j)
      for (int i = 0; i < 21; ++i) centres.push_back({x0 + i * spacing, x0 + j * spacing, 0.1 + k * spacing});
  std::vector<double> radii(centres.size(), 0.002), eps;
  grid.compute(centres, radii, eps);  // warm-up: allocates the bitmaps
  const int repeats = 5;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) grid.compute(centres, radii, eps);
  const double ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
  std::uint64_t marked = 0;
  for (auto m : grid.marked()) marked += m;
  const double solid = marked * grid.subcell_volume();
  const double exact = centres.size() * sphere_volume(0.002);
  std::printf("porous block: %zu spheres, %.3f ms per porosity update, solid volume error %.2e\n", centres.size(),
              ms, solid / exact - 1.0);
  EXPECT_NEAR(solid / exact, 1.0, 0.01);
  EXPECT_LT(ms, 200.0);
}

}  // namespace
}  // namespace laden::coupling
