// The packing before t = 0 (sph.packing.*, src/run/sph_packing.cpp): off, it
// leaves the lattice as generated; on, it moves the particles off the lattice
// and keeps them in the container under the lid, the same way every run.
#include <gtest/gtest.h>

#include <cmath>

#include "kernel.hpp"
#include "lattice.hpp"
#include "sph_packing.hpp"

using namespace laden;
using namespace laden::run;

namespace {

WallPlane plane(const char* name, Vec3 point, Vec3 normal) {
  WallPlane w;
  w.name = name;
  w.point = point;
  w.normal = normal;
  w.kind = WallKind::no_slip;
  return w;
}

// A 2D tank 1 m wide and 1.5 m high, open on top, water 1 m deep, dx = 0.1 m.
struct Tank {
  Domain domain;
  sph::Kernel kernel{sph::WendlandC2(0.15, 2)};
  PackingInput input;
  Tank() {
    domain.dimension = 2;
    domain.lo = Vec3{0, 0, 0};
    domain.hi = Vec3{1, 1.5, 0};
    domain.walls = {plane("xlo", {0, 0, 0}, {1, 0, 0}), plane("xhi", {1, 0, 0}, {-1, 0, 0}),
                    plane("ylo", {0, 0, 0}, {0, 1, 0})};
    input.parameters.rates.eos = {1000.0, 20.0, 7.0, 0.0};
    input.parameters.rates.kinematic_viscosity = 1e-6;
    input.parameters.rates.gravity = Vec3{0, -9.81, 0};
    input.parameters.spacing = 0.1;
    input.parameters.neighbour_skin = 0.2 * 0.15;
    input.kernel = &kernel;
    input.walls = sph::walls_from_domain(domain);
    add_packing_lid(input.walls, Vec3{0, 1, 0}, 1.0);
    input.points = sph::fill_lattice({{Vec3{0, 0, 0}, Vec3{1, 1, 0}, 0.1}}, 2, nullptr);
    input.spacing = 0.1;
    input.reference_density = 1000.0;
  }
};

}  // namespace

TEST(SphPacking, WithoutStepsTheLatticeIsKept) {
  const Tank tank;
  PackingSettings settings;
  settings.steps = 0;
  const auto x = pack_lattice(tank.input, tank.domain, settings);
  ASSERT_EQ(x.size(), 100u);
  for (std::size_t a = 0; a < x.size(); ++a) EXPECT_EQ(x[a], tank.input.points[a].position);
}

TEST(SphPacking, PackedParticlesLeaveTheLatticeStayUnderTheLidAndAreReproducible) {
  const Tank tank;
  PackingSettings settings;
  settings.steps = 300;
  const auto x = pack_lattice(tank.input, tank.domain, settings);
  const auto again = pack_lattice(tank.input, tank.domain, settings);
  ASSERT_EQ(x.size(), 100u);
  double largest = 0.0;
  for (std::size_t a = 0; a < x.size(); ++a) {
    EXPECT_EQ(x[a], again[a]) << a;
    EXPECT_GT(x[a].x, 0.0);
    EXPECT_LT(x[a].x, 1.0);
    EXPECT_GT(x[a].y, 0.0);
    EXPECT_LT(x[a].y, 1.0) << "the lid at the free surface holds the fluid";
    const double moved = norm(x[a] - tank.input.points[a].position);
    EXPECT_LT(moved, 0.5 * 0.1) << a;  // relaxed, not scattered
    largest = std::max(largest, moved);
  }
  EXPECT_GT(largest, 0.01 * 0.1);  // off the lattice
}

TEST(SphPacking, NoSecondLidWhereAWallAlreadyIs) {
  std::vector<sph::WallSurface> walls;
  add_packing_lid(walls, Vec3{0, 1, 0}, 1.0);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].normal, (Vec3{0, -1, 0}));
  add_packing_lid(walls, Vec3{0, 1, 0}, 1.0);
  EXPECT_EQ(walls.size(), 1u);
}
