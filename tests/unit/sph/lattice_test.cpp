#include <gtest/gtest.h>

#include <cmath>

#include "lattice.hpp"

using namespace laden;
using namespace laden::sph;

TEST(Lattice, FillsBoxWithHalfCellMargins) {
  const auto points = fill_lattice({{Vec3{0, 0, 0}, Vec3{0.0038, 0.005, 0}, 0.0002}}, 2, nullptr);
  ASSERT_EQ(points.size(), 19u * 25u);  // the paper's Poiseuille set-up
  EXPECT_NEAR(points.front().position.x, 0.0001, 1e-15);
  EXPECT_NEAR(points.front().position.y, 0.0001, 1e-15);
  EXPECT_NEAR(points.back().position.y, 0.0049, 1e-15);
  EXPECT_NEAR(points.front().cell_volume, 0.0002 * 0.0002, 1e-20);
}

TEST(Lattice, RoundsTheCountAndAdjustsTheSpacing) {
  const auto points = fill_lattice({{Vec3{0, 0, 0}, Vec3{0.064, 0.064, 0.128}, 0.00533}}, 3, nullptr);
  EXPECT_EQ(points.size(), 12u * 12u * 24u);
  EXPECT_NEAR(points.front().cell_volume, std::pow(0.064 / 12, 3), 1e-18);
}

TEST(Lattice, LaterBoxReplacesEarlierAndPredicateExcludes) {
  const std::vector<FillBox> boxes{{Vec3{0, 0, 0}, Vec3{1, 1, 0}, 0.1}, {Vec3{0.4, 0.4, 0}, Vec3{0.6, 0.6, 0}, 0.05}};
  const auto points = fill_lattice(boxes, 2, [](const Vec3& x) { return x.x > 0.05; });
  std::size_t fine = 0, coarse = 0;
  for (const auto& p : points) {
    EXPECT_GT(p.position.x, 0.05);
    (p.spacing == 0.05 ? fine : coarse)++;
  }
  EXPECT_EQ(fine, 16u);
  EXPECT_EQ(coarse, 90u - 4u);  // 10 x 10 minus the first column and the 2 x 2 replaced
}
