// The packing's second stage (sph.packing.gravity_*, src/run/sph_gravity_relaxation.cpp):
// off, the fill is kept; on, the packed fill relaxed under gravity with a
// free surface comes out at rest, in the order of its ids, with its masses,
// inside the tank and the same every run. That it makes the water at rest
// still is checked on the case it was made for, the paper's single-particle
// box (tests/validation/run/sph_cases_test.cpp): in this small 2D tank the
// free surface has motions of its own that grow faster than the stage's
// light damping (measured 0.3 s after release: 4.5 mm/s rms without the
// stage, 5.5 mm/s with 0.5 s of it).
#include <gtest/gtest.h>

#include <cmath>

#include "kernel.hpp"
#include "lattice.hpp"
#include "sph_gravity_relaxation.hpp"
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

// A 2D tank 0.2 m wide, open on top, water 0.2 m deep, dx = 0.01 m (400
// particles), c = 10 sqrt(g H) rounded up; packed 300 steps as stage 1.
struct Tank {
  static constexpr double dx = 0.01, depth = 0.2, rho0 = 1000.0, g = 9.81;
  Domain domain;
  sph::Kernel kernel{sph::WendlandC2(1.5 * dx, 2)};
  sph::WcsphParameters parameters;
  std::vector<sph::WallSurface> walls;
  sph::FluidParticles packed;  // stage 1's positions, hydrostatic densities set there
  Tank() {
    domain.dimension = 2;
    domain.lo = Vec3{0, 0, 0};
    domain.hi = Vec3{0.2, 0.3, 0};
    domain.walls = {plane("xlo", {0, 0, 0}, {1, 0, 0}), plane("xhi", {0.2, 0, 0}, {-1, 0, 0}),
                    plane("ylo", {0, 0, 0}, {0, 1, 0})};
    parameters.rates.eos = {rho0, 15.0, 7.0, 0.0};
    parameters.rates.kinematic_viscosity = 1e-6;
    parameters.rates.density_diffusion = 0.1;
    parameters.rates.gravity = Vec3{0, -g, 0};
    parameters.spacing = dx;
    parameters.neighbour_skin = 0.2 * 1.5 * dx;
    walls = sph::walls_from_domain(domain);
    PackingInput input;
    input.parameters = parameters;
    input.kernel = &kernel;
    input.walls = walls;
    add_packing_lid(input.walls, Vec3{0, 1, 0}, depth);
    input.points = sph::fill_lattice({{Vec3{0, 0, 0}, Vec3{0.2, depth, 0}, dx}}, 2, nullptr);
    input.spacing = dx;
    input.reference_density = rho0;
    PackingSettings first;
    first.steps = 300;
    const auto x = pack_lattice(input, domain, first);
    for (std::size_t a = 0; a < x.size(); ++a) {
      const double rho = parameters.rates.eos.density_at(rho0 * g * std::max(0.0, depth - x[a].y));
      packed.add(x[a], Vec3{}, rho, rho * input.points[a].cell_volume);
    }
  }
};

}  // namespace

TEST(SphGravityRelaxation, WithoutDurationTheFillIsKept) {
  const Tank tank;
  const auto out = relax_under_gravity(tank.parameters, tank.kernel, tank.domain, tank.walls, tank.packed, {});
  ASSERT_EQ(out.owned(), tank.packed.owned());
  for (std::size_t a = 0; a < out.owned(); ++a) {
    EXPECT_EQ(out.position[a], tank.packed.position[a]);
    EXPECT_EQ(out.density[a], tank.packed.density[a]);
  }
}

TEST(SphGravityRelaxation, RelaxedFillIsAtRestInOrderInsideTheTankAndReproducible) {
  const Tank tank;
  GravityRelaxationSettings settings;
  settings.duration = 0.1;
  const auto out = relax_under_gravity(tank.parameters, tank.kernel, tank.domain, tank.walls, tank.packed, settings);
  ASSERT_EQ(out.owned(), tank.packed.owned());
  double moved = 0.0;
  for (std::size_t a = 0; a < out.owned(); ++a) {
    EXPECT_EQ(out.id[a], a);
    EXPECT_EQ(out.velocity[a], Vec3{});
    EXPECT_EQ(out.mass[a], tank.packed.mass[a]) << a;
    EXPECT_GT(out.position[a].x, 0.0);
    EXPECT_LT(out.position[a].x, 0.2);
    EXPECT_GT(out.position[a].y, 0.0);
    EXPECT_LT(out.position[a].y, Tank::depth + 0.5 * Tank::dx) << "no lid: the surface stays where the water is";
    const double d = norm(out.position[a] - tank.packed.position[a]);
    EXPECT_LT(d, 0.5 * Tank::dx) << a;  // relaxed, not scattered
    moved = std::max(moved, d);
  }
  EXPECT_GT(moved, 1e-4 * Tank::dx);  // the stage ran
  const auto again = relax_under_gravity(tank.parameters, tank.kernel, tank.domain, tank.walls, tank.packed, settings);
  for (std::size_t a = 0; a < out.owned(); ++a) EXPECT_EQ(out.position[a], again.position[a]) << a;
}
