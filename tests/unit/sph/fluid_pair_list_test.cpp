// The fluid's pair list (fluid_pair_list.hpp) in cell order: order() and
// rank() are inverse permutations, and every pair of particles closer than
// the reach (found here by trying every pair under the minimum image) is
// listed once, as (rank of one, rank of the other) with the first below the
// second, and no pair farther than the reach is listed. Both ways of
// building it: the cell stencil (a periodic box of five reaches) and the
// 27-cell search it falls back to (a box of 2.2 reaches, too short along a
// periodic axis for the stencil).
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "fluid_pair_list.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

void check_list(double side_in_reaches, unsigned seed) {
  const double support = 0.03, skin = 0.006, reach = support + skin;
  Domain domain;
  domain.dimension = 3;
  domain.lo = Vec3{0, 0, 0};
  domain.hi = Vec3{side_in_reaches * reach, side_in_reaches * reach, side_in_reaches * reach};
  domain.periodic = {true, true, false};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> x(600);
  for (auto& p : x) p = Vec3{u(rng) * domain.hi.x, u(rng) * domain.hi.y, u(rng) * domain.hi.z};
  FluidPairList list(domain, support, skin);
  list.build(x, {});
  const auto& order = list.order();
  const auto& rank = list.rank();
  ASSERT_EQ(order.size(), x.size());
  for (std::size_t a = 0; a < x.size(); ++a) EXPECT_EQ(order[rank[a]], a);
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (std::size_t k = 0; k < x.size(); ++k)
    for (std::uint32_t m : list.partners(k)) {
      EXPECT_LT(k, m);
      EXPECT_TRUE(listed.insert({static_cast<std::uint32_t>(k), m}).second) << "listed twice";
    }
  std::size_t expected = 0;
  for (std::size_t a = 0; a < x.size(); ++a)
    for (std::size_t b = a + 1; b < x.size(); ++b) {
      const bool near = norm(domain.minimum_image(x[a] - x[b])) < reach;
      const auto key = std::minmax(rank[a], rank[b]);
      EXPECT_EQ(listed.count({key.first, key.second}), near ? 1u : 0u) << a << " " << b;
      expected += near ? 1 : 0;
    }
  EXPECT_EQ(list.pair_count(), expected);
  EXPECT_GT(expected, x.size());  // the test sees pairs at all
}

}  // namespace

TEST(FluidPairList, CellStencilListsEveryPairWithinTheReachOnce) { check_list(5.0, 3); }

TEST(FluidPairList, FallbackSearchListsEveryPairWithinTheReachOnce) { check_list(2.2, 4); }
