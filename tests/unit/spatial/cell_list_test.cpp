#include <gtest/gtest.h>

#include <random>

#include "cell_list.hpp"
#include "errors.hpp"

namespace laden {
namespace {

Domain box(bool periodic_x) {
  Domain d;
  d.lo = {0, 0, 0};
  d.hi = {1, 0.6, 0.5};
  d.periodic = {periodic_x, false, false};
  return d;
}

// 400 points uniformly in the domain.
std::vector<Vec3> random_points(const Domain& domain, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(400);
  for (auto& p : x) p = {domain.lo.x + u(rng) * domain.length().x, domain.lo.y + u(rng) * domain.length().y,
                         domain.lo.z + u(rng) * domain.length().z};
  return x;
}

// The cell list must find exactly the pairs a brute-force search finds.
void compare_with_brute_force(const Domain& domain, double radius) {
  const std::vector<Vec3> x = random_points(domain, 7);
  CellList cells(domain, radius);
  cells.build(x);
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> found;
    cells.for_each_near(x[i], radius, [&](std::uint32_t j, const Vec3& d, double r2) {
      EXPECT_NEAR(r2, norm2(d), 1e-15);
      found.push_back(j);
    });
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (norm2(domain.minimum_image(x[i] - x[j])) < radius * radius) expected.push_back(static_cast<std::uint32_t>(j));
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "point " << i;
  }
}

// The cell stencil of for_each_cell_near, with cells of half the radius and
// the periodic shifts, must find the same pairs; a stencil that would visit
// a periodic cell twice is refused.
void compare_stencil_with_brute_force(const Domain& domain, double radius) {
  const std::vector<Vec3> x = random_points(domain, 9);
  CellList cells(domain, 0.5 * radius);
  cells.build(x);
  ASSERT_TRUE(cells.cell_stencil_fits(radius));
  const auto order = cells.order();
  for (std::size_t i = 0; i < x.size(); ++i) {
    std::vector<std::uint32_t> found;
    const bool visited = cells.for_each_cell_near(x[i], radius, [&](std::uint32_t first, std::uint32_t last, const Vec3& shift) {
      for (std::uint32_t k = first; k < last; ++k)
        if (norm2(x[i] - (x[order[k]] + shift)) < radius * radius) found.push_back(order[k]);
    });
    ASSERT_TRUE(visited);
    std::vector<std::uint32_t> expected;
    for (std::size_t j = 0; j < x.size(); ++j)
      if (norm2(domain.minimum_image(x[i] - x[j])) < radius * radius) expected.push_back(static_cast<std::uint32_t>(j));
    std::sort(found.begin(), found.end());
    ASSERT_EQ(found, expected) << "point " << i;
  }
}

TEST(CellList, CellStencilMatchesBruteForce) {
  compare_stencil_with_brute_force(box(false), 0.12);
  compare_stencil_with_brute_force(box(true), 0.12);
}

TEST(CellList, CellStencilRefusesTooFewPeriodicCells) {
  CellList cells(box(true), 0.2);  // 5 cells along x: a stencil of 2 cells each way fits, 3 do not
  EXPECT_TRUE(cells.cell_stencil_fits(0.39));
  EXPECT_FALSE(cells.cell_stencil_fits(0.41));
  std::vector<Vec3> x{{0.5, 0.3, 0.25}};
  cells.build(x);
  EXPECT_FALSE(cells.for_each_cell_near(x[0], 0.41, [](std::uint32_t, std::uint32_t, const Vec3&) { FAIL(); }));
}

TEST(CellList, MatchesBruteForceInABox) { compare_with_brute_force(box(false), 0.12); }
TEST(CellList, MatchesBruteForceAcrossPeriodicSides) { compare_with_brute_force(box(true), 0.12); }
TEST(CellList, MatchesBruteForceWithFewPeriodicCells) { compare_with_brute_force(box(true), 0.4); }

TEST(CellList, PeriodicImageOffsetPointsAcrossTheBoundary) {
  Domain d = box(true);
  std::vector<Vec3> x{{0.01, 0.3, 0.25}, {0.99, 0.3, 0.25}};
  CellList cells(d, 0.1);
  cells.build(x);
  int hits = 0;
  cells.for_each_near(x[0], 0.05, [&](std::uint32_t j, const Vec3& dx, double) {
    if (j == 1) {
      EXPECT_NEAR(dx.x, 0.02, 1e-12);
      ++hits;
    }
  });
  EXPECT_EQ(hits, 1);
}

TEST(CellList, RejectsPeriodicAxisShorterThanTwoRadii) {
  Domain d = box(true);
  EXPECT_THROW(CellList(d, 0.6), InputError);
}

TEST(Domain, WrapMapsIntoTheBox) {
  Domain d = box(true);
  EXPECT_NEAR(d.wrap({1.25, 0.1, 0.1}).x, 0.25, 1e-15);
  EXPECT_NEAR(d.wrap({-0.25, 0.1, 0.1}).x, 0.75, 1e-15);
  EXPECT_NEAR(d.wrap({1.25, 0.7, 0.1}).y, 0.7, 1e-15);  // non-periodic axis untouched
}

}  // namespace
}  // namespace laden
