// The fixed wall particles of the "adami" wall model (Adami, Hu & Adams
// 2012): where they are built, and the state extrapolated from the fluid.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "wall_particles.hpp"
#include "wall_pressure_extrapolation.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

WallPlane plane(const char* name, Vec3 point, Vec3 normal, WallKind kind) {
  WallPlane w;
  w.name = name;
  w.point = point;
  w.normal = normal;
  w.kind = kind;
  return w;
}

// A closed 2D box [0, 1]^2 with walls of the given kind on all four faces.
Domain closed_box_2d(WallKind kind) {
  Domain d;
  d.dimension = 2;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{1, 1, 0};
  d.walls = {plane("xlo", {0, 0, 0}, {1, 0, 0}, kind), plane("xhi", {1, 0, 0}, {-1, 0, 0}, kind),
             plane("ylo", {0, 0, 0}, {0, 1, 0}, kind), plane("yhi", {0, 1, 0}, {0, -1, 0}, kind)};
  return d;
}

}  // namespace

TEST(WallParticles, FillTheLayersBehindEveryWallAndEachCornerOnce) {
  const Domain domain = closed_box_2d(WallKind::no_slip);
  const auto walls = walls_from_domain(domain);
  const double dx = 0.1, support = 0.26;
  const WallParticles w = build_wall_particles(domain, walls, dx, support, 0.0);
  // Worked out by hand: three layers at depths 0.05, 0.15, 0.25 behind each
  // of the four sides of ten points (120), and in each corner the pairs of
  // depths (a, b) with a^2 + b^2 < 0.26^2: (.05,.05), (.05,.15), (.15,.05),
  // (.05,.25), (.25,.05), (.15,.15), six per corner (24).
  EXPECT_EQ(w.size(), 144u);
  EXPECT_NEAR(w.volume, dx * dx, 1e-15);
  std::set<std::pair<long, long>> seen;
  for (std::size_t k = 0; k < w.size(); ++k) {
    const Vec3 x = w.position[k];
    EXPECT_FALSE(x.x > 0 && x.x < 1 && x.y > 0 && x.y < 1) << "a wall particle in the fluid at " << x.x << ", " << x.y;
    EXPECT_TRUE(seen.insert({std::lround(x.x * 1000), std::lround(x.y * 1000)}).second) << "twice: " << x.x << ", " << x.y;
    EXPECT_NEAR(norm(w.normal[k]), 1.0, 1e-12);
  }
}

TEST(WallParticles, OpenFacesAndPeriodicAxesHaveNone) {
  Domain domain = closed_box_2d(WallKind::no_slip);
  domain.periodic = {true, false, false};
  domain.walls = {domain.walls[2], plane("yhi", {0, 1, 0}, {0, -1, 0}, WallKind::open)};
  const WallParticles w = build_wall_particles(domain, walls_from_domain(domain), 0.1, 0.26, 0.0);
  EXPECT_EQ(w.size(), 30u);  // the floor's three layers of ten
  for (const auto& x : w.position) EXPECT_LT(x.y, 0.0);
}

TEST(WallParticles, CylinderRingsLieInsideTheSurface) {
  Domain domain;
  domain.dimension = 2;
  domain.lo = Vec3{0, 0, 0};
  domain.hi = Vec3{1, 1, 0};
  domain.periodic = {true, true, false};
  const std::vector<WallSurface> walls = {
      make_cylinder("c", Vec3{0.5, 0.5, 0}, Vec3{0, 0, 1}, 0.2, SlipCondition::no_slip, Vec3{})};
  const WallParticles w = build_wall_particles(domain, walls, 0.02, 0.052, 0.0);
  // Rings at r = 0.19, 0.17, 0.15 with round(2 pi r / dx) points: 60 + 53 + 47.
  EXPECT_EQ(w.size(), 160u);
  for (std::size_t k = 0; k < w.size(); ++k) {
    const double r = norm(w.position[k] - Vec3{0.5, 0.5, 0});
    EXPECT_LT(r, 0.2);
    EXPECT_GT(r, 0.2 - 0.052);
    EXPECT_NEAR(dot(w.normal[k], (w.position[k] - Vec3{0.5, 0.5, 0}) / r), 1.0, 1e-12);
  }
}

// Eq. 27 of Adami et al. is exact for a hydrostatic fluid: with p_f =
// rho0 g (Y - y_f) and uniform density, sum p_f W / sum W = rho0 g (Y - y_bar)
// and the body-force term adds rho0 g (y_bar - y_w), whatever the weights, so
// p_w = rho0 g (Y - y_w); the density then follows the inverse of eq:state.
TEST(WallPressureExtrapolation, ContinuesTheHydrostaticLineBehindTheFloorAndSideWalls) {
  const Domain domain = closed_box_2d(WallKind::no_slip);
  const auto walls = walls_from_domain(domain);
  const double dx = 0.05, h = 0.065;
  const Kernel kernel = WendlandC2(h, 2);
  const WallParticles wall = build_wall_particles(domain, walls, dx, kernel_support(kernel), 0.0);
  const double rho0 = 1000.0, g = 9.81, Y = 1.0;
  const TaitEquationOfState eos{rho0, 20.0, 7.0, 0.0};
  FluidParticles fluid;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      fluid.add(Vec3{(i + 0.5) * dx, (j + 0.5) * dx, 0}, Vec3{0.3, -0.1, 0}, rho0, rho0 * dx * dx);
      fluid.pressure.back() = rho0 * g * (Y - (j + 0.5) * dx);
    }
  WallNeighbours neighbours(domain, wall.position, kernel_support(kernel));
  neighbours.build(fluid.position);
  WallState state;
  extrapolate_wall_state(kernel, domain, wall, walls, neighbours, fluid, eos, Vec3{0, -g, 0}, false, state);
  int checked = 0;
  for (std::size_t k = 0; k < wall.size(); ++k) {
    if (neighbours.wall_start()[k] == neighbours.wall_start()[k + 1]) continue;
    const double expected = rho0 * g * (Y - wall.position[k].y);
    EXPECT_NEAR(state.pressure[k], expected, 1e-9 * rho0 * g) << "at " << wall.position[k].x << ", " << wall.position[k].y;
    EXPECT_NEAR(state.density[k], eos.density_at(expected), 1e-9 * rho0);
    // No-slip, wall at rest: u_w = -v~ = -(0.3, -0.1) (eq. 23).
    EXPECT_NEAR(state.viscous_velocity[k].x, -0.3, 1e-12);
    EXPECT_NEAR(state.viscous_velocity[k].y, 0.1, 1e-12);
    ++checked;
  }
  // The two layers within reach of the fluid (the third, 0.125 deep, is
  // beyond 2h = 0.13 of the first fluid layer): 4 x 2 x 20 sides and corners.
  EXPECT_GT(checked, 160);
}

TEST(WallPressureExtrapolation, FreeSlipKeepsTheFluidsTangentialVelocity) {
  const Domain domain = closed_box_2d(WallKind::free_slip);
  const auto walls = walls_from_domain(domain);
  const double dx = 0.05;
  const Kernel kernel = WendlandC2(0.065, 2);
  const WallParticles wall = build_wall_particles(domain, walls, dx, kernel_support(kernel), 0.0);
  FluidParticles fluid;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) fluid.add(Vec3{(i + 0.5) * dx, (j + 0.5) * dx, 0}, Vec3{0.3, -0.1, 0}, 1000.0, 2.5);
  WallNeighbours neighbours(domain, wall.position, kernel_support(kernel));
  neighbours.build(fluid.position);
  WallState state;
  extrapolate_wall_state(kernel, domain, wall, walls, neighbours, fluid, TaitEquationOfState{}, Vec3{}, true, state);
  for (std::size_t k = 0; k < wall.size(); ++k) {
    const Vec3 x = wall.position[k];
    if (!(x.x > 0 && x.x < 1 && x.y < 0)) continue;  // the floor, away from the corners
    if (neighbours.wall_start()[k] == neighbours.wall_start()[k + 1]) continue;  // out of the fluid's reach
    // Tangential (x) part kept, normal (y) part mirrored.
    EXPECT_NEAR(state.viscous_velocity[k].x, 0.3, 1e-12);
    EXPECT_NEAR(state.viscous_velocity[k].y, 0.1, 1e-12);
  }
}
