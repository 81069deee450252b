// The fixed wall particles of the "adami" wall model (Adami, Hu & Adams
// 2012): where they are built, and the state extrapolated from the fluid.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "wall_particles.hpp"
#include "wall_pressure_extrapolation.hpp"
#include "wcsph_solver.hpp"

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

// Without the floor, a wall under the fluid's deep tension (beyond
// -rho0 c^2 / gamma, where eq:state has no density) keeps a pressure and a
// density that eq:state relates: p_w = p(rho_w), rho_w > 0.
TEST(WallPressureExtrapolation, DeepTensionKeepsPressureAndDensityOnTheEquationOfState) {
  const Domain domain = closed_box_2d(WallKind::no_slip);
  const auto walls = walls_from_domain(domain);
  const double dx = 0.05;
  const Kernel kernel = WendlandC2(0.065, 2);
  const WallParticles wall = build_wall_particles(domain, walls, dx, kernel_support(kernel), 0.0);
  const TaitEquationOfState eos{1000.0, 20.0, 7.0, 0.0};
  FluidParticles fluid;
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) {
      fluid.add(Vec3{(i + 0.5) * dx, (j + 0.5) * dx, 0}, Vec3{}, 1000.0, 2.5);
      fluid.pressure.back() = -2.0 * eos.stiffness();  // twice the tension eq:state can hold
    }
  WallNeighbours neighbours(domain, wall.position, kernel_support(kernel));
  neighbours.build(fluid.position);
  WallState state;
  extrapolate_wall_state(kernel, domain, wall, walls, neighbours, fluid, eos, Vec3{}, false, state);
  int checked = 0;
  for (std::size_t k = 0; k < wall.size(); ++k) {
    if (neighbours.wall_start()[k] == neighbours.wall_start()[k + 1]) continue;
    ASSERT_GT(state.density[k], 0.0);
    // (rho_w / rho0)^7 = 1e-3 by hand: p = rho0 c^2 / 7 (1e-3 - 1).
    EXPECT_NEAR(state.pressure[k], eos.stiffness() * (1e-3 - 1.0), 1e-9 * eos.stiffness());
    EXPECT_NEAR(eos.pressure(state.density[k], state.fluid_fraction[k]), state.pressure[k], 1e-9 * eos.stiffness());
    ++checked;
  }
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

// A 2D column of water at rest on the hydrostatic line, in a box 0.2 m wide
// closed by adami wall particles, open on top, n x n particles (depth 0.2 m).
// The fluid's pair terms are antisymmetric, so the sum of m_a a_a over the
// fluid at the first evaluation is the walls' force plus the weight. The
// walls push equally from both sides (x: zero to rounding). Vertically: where
// the wall particles complete every support, the symmetric pressure term
// applied to the linear hydrostatic field gives each particle
// -(1/rho) dp/dy M = g M, with M = -sum_b V_b F(r_ab) (y_b - y_a)^2 the
// lattice's second moment of the kernel gradient (1 in the continuum), so
// the net force is (M - 1) times the weight, at any dx. M is summed here on
// the infinite lattice, independently of the solver. Returns the net
// vertical force over the weight.
double net_vertical_force_on_a_column_at_rest(int n) {
  const double width = 0.2, depth = 0.2, dx = depth / n, g = 9.81, rho0 = 1000.0, c = 20.0;
  Domain domain = closed_box_2d(WallKind::no_slip);
  domain.hi = Vec3{width, 1.5 * depth, 0};
  domain.walls = {plane("xlo", {0, 0, 0}, {1, 0, 0}, WallKind::no_slip),
                  plane("xhi", {width, 0, 0}, {-1, 0, 0}, WallKind::no_slip),
                  plane("ylo", {0, 0, 0}, {0, 1, 0}, WallKind::no_slip)};
  WcsphParameters p;
  p.rates.eos = {rho0, c, 7.0, 0.0};
  p.rates.kinematic_viscosity = 1e-6;
  p.rates.gravity = Vec3{0, -g, 0};
  p.spacing = dx;
  p.neighbour_skin = 0.2 * 1.3 * dx;
  p.wall_model = WallModel::adami;
  FluidParticles fluid;
  double mass = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double y = (j + 0.5) * dx;
      const double rho = p.rates.eos.density_at(rho0 * g * (depth - y));
      fluid.add(Vec3{(i + 0.5) * dx, y, 0}, Vec3{}, rho, rho * dx * dx);
      mass += rho * dx * dx;
    }
  WcsphSolver solver(p, WendlandC2(1.3 * dx, 2), domain, walls_from_domain(domain), std::move(fluid));
  solver.initialize();
  EXPECT_NE(solver.wall_particles(), nullptr);
  Vec3 force;
  const auto& q = solver.particles();
  for (std::size_t a = 0; a < q.size(); ++a) force += q.mass[a] * q.acceleration[a];
  const double weight = mass * g;
  EXPECT_LT(std::abs(force.x), 1e-9 * weight) << "n = " << n;
  return force.y / weight;
}

TEST(AdamiWalls, CarryTheWeightOfAColumnAtRest) {
  // M for Wendland C2 at h = 1.3 dx on the square lattice (scale-free: dx = 1).
  const WendlandC2 kernel(1.3, 2);
  double M = 0.0;
  for (int j = -3; j <= 3; ++j)
    for (int i = -3; i <= 3; ++i) {
      const double r = std::sqrt(double(i * i + j * j));
      if (r == 0.0 || r >= kernel.support()) continue;
      M -= kernel.gradient_over_r(r) * j * j;
    }
  for (const int n : {20, 40}) {
    const double net = net_vertical_force_on_a_column_at_rest(n);
    std::cout << n << " x " << n << ": net vertical force / weight " << net << ", lattice M - 1 = " << M - 1.0 << "\n";
    // The rest (0.25% here, the same at both dx) is within the fluid's
    // compression at the floor, rho0 g H / (rho0 c^2) = 0.49%.
    EXPECT_NEAR(net, M - 1.0, 9.81 * 0.2 / (20.0 * 20.0)) << "n = " << n;
  }
}
