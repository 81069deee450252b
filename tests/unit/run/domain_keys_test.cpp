// The container from its keys: domain_from_config (src/spatial) on a Config
// validated against the domain keys run declares.
#include <gtest/gtest.h>

#include "case_keys.hpp"
#include "domain.hpp"
#include "errors.hpp"

namespace laden {
namespace {

Domain parse(const std::string& text) {
  Schema schema;
  run::declare_domain_keys(schema);
  return domain_from_config(Config::parse(text, "case.toml", {}, schema));
}

TEST(Domain, BoxFacesBecomeWallsExceptPeriodicAndOpen) {
  const auto d = parse(
      "[domain]\nlo = [0,0,0]\nhi = [1,1,2]\nperiodic = [\"x\"]\nwalls = \"free-slip\"\n"
      "[[walls]]\nface = \"zhi\"\nfluid = \"open\"\n[[walls]]\nface = \"zlo\"\nfluid = \"no-slip\"\nfriction = 0.3\n");
  ASSERT_EQ(d.walls.size(), 3u);  // ylo, yhi free-slip; zlo no-slip; zhi open; x periodic
  EXPECT_TRUE(d.periodic[0]);
  int no_slip = 0;
  for (const auto& w : d.walls) {
    if (w.name == "zlo") {
      EXPECT_EQ(w.kind, WallKind::no_slip);
      EXPECT_DOUBLE_EQ(*w.friction, 0.3);
      EXPECT_EQ(w.normal, Vec3(0, 0, 1));
      ++no_slip;
    } else {
      EXPECT_EQ(w.kind, WallKind::free_slip);
      EXPECT_FALSE(w.friction.has_value());
    }
  }
  EXPECT_EQ(no_slip, 1);
}

TEST(Domain, TwoDimensionalCaseHasFourFaces) {
  const auto d = parse("[case]\ndimension = 2\n[domain]\nlo = [0,0,0]\nhi = [1,1,0]\nperiodic = [\"x\"]\n");
  EXPECT_EQ(d.walls.size(), 2u);
}

TEST(Domain, ExtraPlaneHasUnitNormal) {
  const auto d = parse("[domain]\nlo = [0,0,0]\nhi = [1,1,1]\nperiodic = [\"x\",\"y\",\"z\"]\n"
                       "[[walls]]\npoint = [0,0,0.5]\nnormal = [0,0,2]\n");
  ASSERT_EQ(d.walls.size(), 1u);
  EXPECT_EQ(d.walls[0].normal, Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(d.walls[0].signed_distance({0.3, 0.3, 0.75}), 0.25);
}

TEST(Domain, InvalidBoxesAreInputErrors) {
  EXPECT_THROW(parse("[domain]\nlo = [0,0,0]\nhi = [1,0,1]\n"), InputError);
  EXPECT_THROW(parse("[domain]\nlo = [0,0,0]\nhi = [1,1,1]\nperiodic = [\"z\"]\n[[walls]]\nface = \"zlo\"\n"),
               InputError);
  EXPECT_THROW(parse("[domain]\nlo = [0,0,0]\nhi = [1,1,1]\n[[walls]]\nnormal = [0,0,0]\n"), InputError);
}

}  // namespace
}  // namespace laden
