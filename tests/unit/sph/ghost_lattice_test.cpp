#include <gtest/gtest.h>

#include "ghost_lattice.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

struct WallFixture {
  Kernel kernel = make_kernel("cubic_spline", 0.24e-3, 2);
  GhostLattice lattice{kernel, 0.2e-3, 2, 0.1};
  WallSurface wall;
  GhostPhysics physics{5e-4, Vec3{}, 0.25 * 0.2e-3};
  WallFixture() {
    wall.point = Vec3{0, 0, 0};
    wall.normal = Vec3{0, 1, 0};
  }
  GhostRates rates(const Vec3& velocity, double d, double pressure = 0.0) const {
    GhostRates r;
    add_wall_ghosts(lattice, {velocity, 1000.0, pressure, Vec3{}}, {d, wall.normal}, wall, nullptr, 0, nullptr, 0,
                    physics, r);
    return r;
  }
};

}  // namespace

TEST(GhostLattice, NoSlipWallDragsTangentialMotionFreeSlipDoesNot) {
  WallFixture s;
  const auto no_slip = s.rates(Vec3{0.01, 0, 0}, 0.1e-3);
  EXPECT_LT(no_slip.acceleration.x, 0.0);  // eq:bound-vel-visco: drag towards u_bc = 0
  EXPECT_NEAR(no_slip.acceleration.y, 0.0, 1e-12);
  EXPECT_EQ(no_slip.density_rate, 0.0);  // eq:bound-vel-cont: no normal motion, no compression
  s.wall.condition = SlipCondition::free_slip;
  const auto free_slip = s.rates(Vec3{0.01, 0, 0}, 0.1e-3);
  EXPECT_NEAR(free_slip.acceleration.x, 0.0, 1e-12);
}

TEST(GhostLattice, MovingWallDragsTheFluidAlong) {
  WallFixture s;
  s.wall.velocity = Vec3{0.02, 0, 0};
  EXPECT_GT(s.rates(Vec3{0.01, 0, 0}, 0.1e-3).acceleration.x, 0.0);
  EXPECT_NEAR(s.rates(Vec3{0.02, 0, 0}, 0.1e-3).acceleration.x, 0.0, 1e-12);
}

TEST(GhostLattice, ApproachingTheWallCompressesAndPressureRepels) {
  WallFixture s;
  EXPECT_GT(s.rates(Vec3{0, -0.01, 0}, 0.1e-3).density_rate, 0.0);
  EXPECT_LT(s.rates(Vec3{0, 0.01, 0}, 0.1e-3).density_rate, 0.0);
  EXPECT_GT(s.rates(Vec3{}, 0.1e-3, 100.0).acceleration.y, 0.0);
  // Beyond the support minus half a layer there are no ghosts.
  const auto far = s.rates(Vec3{0.01, -0.01, 0}, 0.48e-3, 100.0);
  EXPECT_EQ(far.density_rate, 0.0);
  EXPECT_EQ(norm(far.acceleration), 0.0);
}

TEST(GhostLattice, ContinuousInTheWallDistance) {
  // Layers are anchored at the wall: the ghost set changes only at the support edge.
  WallFixture s;
  const Vec3 u{0.01, -0.01, 0};
  for (double d = 0.05e-3; d < 0.45e-3; d += 0.01e-3) {
    const auto a = s.rates(u, d, 50.0), b = s.rates(u, d + 1e-9, 50.0);
    EXPECT_NEAR(a.acceleration.y, b.acceleration.y, 1e-3 * std::abs(a.acceleration.y) + 1e-9) << d;
    EXPECT_NEAR(a.density_rate, b.density_rate, 1e-3 * std::abs(a.density_rate) + 1e-9) << d;
  }
}

TEST(GhostLattice, TangentFrameIsOrthonormal) {
  Vec3 t1, t2;
  const Vec3 n = Vec3{1, 2, 2} / 3.0;
  tangent_frame(n, 3, t1, t2);
  EXPECT_NEAR(dot(n, t1), 0, 1e-15);
  EXPECT_NEAR(dot(n, t2), 0, 1e-15);
  EXPECT_NEAR(dot(t1, t2), 0, 1e-15);
  EXPECT_NEAR(norm(t1), 1, 1e-15);
  tangent_frame(Vec3{0, 0, 1}, 3, t1, t2);
  EXPECT_EQ(std::abs(t1.y), 1.0);  // axis-aligned walls keep an axis-aligned lattice
}
