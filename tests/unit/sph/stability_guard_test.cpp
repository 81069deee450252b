// The SPH stability guard's messages: the offending particle with the wall
// nearest to it and its distance, and the warning when the flow leaves the
// weakly compressible range (max |u| / c above 0.1), which names the sound
// speed that brings it back.
#include <gtest/gtest.h>

#include <string>

#include "errors.hpp"
#include "stability_guard.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

// The unit square [0, 1]^2, a no-slip plane on each face.
Domain unit_box() {
  Domain d;
  d.dimension = 2;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{1, 1, 0};
  d.periodic = {false, false, true};
  const auto face = [](const char* name, Vec3 point, Vec3 normal) {
    WallPlane w;
    w.name = name;
    w.point = point;
    w.normal = normal;
    w.kind = WallKind::no_slip;
    return w;
  };
  d.walls = {face("left", {0, 0, 0}, {1, 0, 0}), face("right", {1, 0, 0}, {-1, 0, 0}),
             face("floor", {0, 0, 0}, {0, 1, 0}), face("top", {0, 1, 0}, {0, -1, 0})};
  return d;
}

std::string guard_message(const FluidParticles& p, const Domain& domain) {
  try {
    check_stability(p, 0.5, 1000.0, 10.0, StabilityLimits{}, domain, walls_from_domain(domain));
  } catch (const NumericalError& e) {
    return e.what();
  }
  return "";
}

TEST(StabilityGuard, NamesTheNearestWallAndTheDistanceToIt) {
  const Domain domain = unit_box();
  FluidParticles p;
  p.add(Vec3{0.5, 0.5, 0}, Vec3{}, 1000.0, 1.0);
  p.add(Vec3{0.998, 0.4, 0}, Vec3{}, 1400.0, 1.0);  // 40% above rho0, 2 mm from the right wall
  const std::string m = guard_message(p, domain);
  EXPECT_NE(m.find("fluid particle 1"), std::string::npos) << m;
  EXPECT_NE(m.find("density 1400"), std::string::npos) << m;
  EXPECT_NE(m.find("2 mm from wall 'right'"), std::string::npos) << m;
}

TEST(StabilityGuard, AStillFluidInsideTheLimitsPasses) {
  FluidParticles p;
  p.add(Vec3{0.5, 0.5, 0}, Vec3{0.5, 0, 0}, 1010.0, 1.0);
  EXPECT_EQ(guard_message(p, unit_box()), "");
}

TEST(StabilityGuard, WarnsAboveATenthOfTheSoundSpeedAndNamesTheSpeedToSet) {
  const Domain domain = unit_box();
  const auto walls = walls_from_domain(domain);
  FluidParticles p;
  p.add(Vec3{0.5, 0.5, 0}, Vec3{0.9, 0, 0}, 1000.0, 1.0);  // 0.09 c: quiet
  EXPECT_FALSE(fast_flow_warning(p, 0.1, 10.0, StabilityLimits{}, domain, walls).has_value());
  p.add(Vec3{0.5, 0.95, 0}, Vec3{0, 1.5, 0}, 1000.0, 1.0);  // 0.15 c, 50 mm below the top
  const auto w = fast_flow_warning(p, 0.2, 10.0, StabilityLimits{}, domain, walls);
  ASSERT_TRUE(w.has_value());
  EXPECT_NE(w->find("max |u| / c = 0.15"), std::string::npos) << *w;
  EXPECT_NE(w->find("fluid particle 1"), std::string::npos) << *w;
  EXPECT_NE(w->find("50 mm from wall 'top'"), std::string::npos) << *w;
  // 1.5 m/s at 0.1 c needs c = 15 m/s.
  EXPECT_NE(w->find("sph.sound_speed to at least 15 m/s"), std::string::npos) << *w;
  StabilityLimits never;
  never.warn_speed_ratio = 0.0;
  EXPECT_FALSE(fast_flow_warning(p, 0.2, 10.0, never, domain, walls).has_value());
}

}  // namespace
