// Building blocks of the FVM solver: grid from the shared container, ghost
// conditions seen through velocity sampling, the projection, the TVD
// limiters, planar Couette flow and the numerical guards.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "convection_scheme.hpp"
#include "errors.hpp"
#include "fvm_solver.hpp"

namespace laden::fvm {
namespace {

Domain box_domain() {
  Domain d;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{1, 2, 3};
  d.periodic = {true, false, false};
  for (int f = 2; f < 6; ++f) {
    WallPlane w;
    w.name = "face" + std::to_string(f);
    const int axis = f / 2;
    w.point = (f % 2 == 0) ? d.lo : d.hi;
    w.normal[axis] = (f % 2 == 0) ? 1.0 : -1.0;
    w.kind = f == 3 ? WallKind::free_slip : WallKind::no_slip;
    if (f == 4) w.velocity = Vec3{0.5, 0.0, 0.7};  // the normal part is dropped
    if (f != 5) d.walls.push_back(w);                 // zhi: no wall, so open
  }
  return d;
}

TEST(FvmGrid, FacesFromTheSharedContainer) {
  const Grid grid = grid_from_domain(box_domain(), {4, 5, 6});
  EXPECT_TRUE(grid.periodic(0));
  EXPECT_EQ(grid.face(1, 0).kind, FaceKind::no_slip);
  EXPECT_EQ(grid.face(1, 1).kind, FaceKind::free_slip);
  EXPECT_EQ(grid.face(2, 0).kind, FaceKind::no_slip);
  EXPECT_EQ(grid.face(2, 0).wall_velocity, (Vec3{0.5, 0.0, 0.0}));
  EXPECT_EQ(grid.face(2, 1).kind, FaceKind::open);
  EXPECT_DOUBLE_EQ(grid.h(1), 0.4);
  EXPECT_EQ(grid.unknown_faces(0), 4);
  EXPECT_EQ(grid.unknown_faces(1), 4);
  Domain tilted = box_domain();
  WallPlane w;
  w.name = "ramp";
  w.point = Vec3{0.5, 1, 1};
  w.normal = Vec3{0, 0.6, 0.8};
  tilted.walls.push_back(w);
  EXPECT_THROW(grid_from_domain(tilted, {4, 5, 6}), InputError);
}

TEST(FvmSolver, TrilinearSamplingSeesTheWallVelocity) {
  std::array<BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = FaceKind::periodic;
  faces[4].kind = faces[5].kind = FaceKind::periodic;
  faces[3].wall_velocity = Vec3{2.0, 0.0, 0.0};
  faces[2].kind = FaceKind::free_slip;
  FvmSolver solver(Grid(Vec3{}, Vec3{1, 1, 1}, {4, 8, 4}, faces), FvmSettings{});
  solver.set_velocity([](const Vec3& x) { return Vec3{1.0 + x.y, 0.0, 0.0}; });
  // At the moving no-slip wall y = 1 the interpolated u is the wall's.
  EXPECT_NEAR(solver.velocity_at({0.3, 1.0, 0.5}, VelocitySampling::trilinear).x, 2.0, 1e-12);
  // Inside: linear data are reproduced.
  EXPECT_NEAR(solver.velocity_at({0.3, 0.55, 0.5}, VelocitySampling::trilinear).x, 1.55, 1e-12);
  // At the free-slip wall y = 0 the value is the mirror (zero gradient).
  EXPECT_NEAR(solver.velocity_at({0.3, 0.0, 0.5}, VelocitySampling::trilinear).x, 1.0625, 1e-12);
  // Cell sampling: the cell containing the point.
  EXPECT_NEAR(solver.velocity_at({0.3, 0.55, 0.5}, VelocitySampling::cell).x, 1.0 + 0.5625, 1e-12);
}

TEST(FvmSolver, ProjectionMakesARandomFieldDivergenceFree) {
  std::array<BoundaryFace, 6> faces;  // closed box of no-slip walls
  FvmSettings settings;
  settings.viscosity = 0.0;  // inviscid: the step is the projection plus convection
  settings.pressure.tolerance = 1e-13;
  FvmSolver solver(Grid(Vec3{}, Vec3{1.0, 0.7, 0.5}, {10, 7, 5}, faces), settings);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  solver.set_velocity([&](const Vec3&) { return Vec3{u(rng), u(rng), u(rng)}; });
  solver.advance(1e-4);
  EXPECT_LT(solver.continuity_residual(), 1e-11);
  EXPECT_GT(solver.max_speed(), 0.1);
  EXPECT_GT(solver.last_step().pressure.iterations, 0);
}

TEST(ConvectionScheme, LimitersAreBoundedAndExactOnLinearData) {
  for (auto scheme : {ConvectionScheme::van_leer, ConvectionScheme::minmod}) {
    // Linear data: the face value is the midpoint (second order).
    EXPECT_DOUBLE_EQ(limited_face_value(scheme, 1.0, 2.0, 3.0), 2.5);
    // An extremum: upwind value (bounded).
    EXPECT_DOUBLE_EQ(limited_face_value(scheme, 3.0, 2.0, 3.0), 2.0);
    // Steep downstream: stays between upwind and downwind.
    const double v = limited_face_value(scheme, 1.9, 2.0, 10.0);
    EXPECT_GE(v, 2.0);
    EXPECT_LE(v, 10.0);
  }
  EXPECT_DOUBLE_EQ(convected_value(ConvectionScheme::upwind, -1.0, 0.0, 1.0, 2.0, 3.0), 2.0);
  EXPECT_THROW(convection_scheme_from_name("quick"), InputError);
}

TEST(FvmSolver, PlanarCouetteFlowIsLinear) {
  std::array<BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = FaceKind::periodic;
  faces[4].kind = faces[5].kind = FaceKind::periodic;
  faces[3].wall_velocity = Vec3{0.0, 0.0, 1.0};  // y hi moves along z
  FvmSettings settings;
  settings.density = 1.0;
  settings.viscosity = 1.0;
  settings.max_dt = 0.02;
  FvmSolver solver(Grid(Vec3{}, Vec3{0.5, 1.0, 0.25}, {2, 10, 3}, faces), settings);
  while (solver.time() < 3.0) solver.advance(solver.stable_time_step());
  for (int j = 0; j < 10; ++j) EXPECT_NEAR(solver.face_velocity(2, 1, j, 1), (j + 0.5) / 10.0, 1e-9);
}

TEST(FvmSolver, NaNAndDivergenceStopWithANumericalError) {
  std::array<BoundaryFace, 6> faces;
  FvmSolver solver(Grid(Vec3{}, Vec3{1, 1, 1}, {4, 4, 4}, faces), FvmSettings{});
  solver.set_velocity([](const Vec3& x) {
    return x.x > 0.5 && x.y > 0.5 ? Vec3{std::numeric_limits<double>::quiet_NaN(), 0, 0} : Vec3{};
  });
  try {
    solver.advance(1e-3);
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("t = "), std::string::npos) << what;
    EXPECT_NE(what.find("NaN"), std::string::npos) << what;
  }
  FvmSolver fast(Grid(Vec3{}, Vec3{1, 1, 1}, {4, 4, 4}, faces), FvmSettings{});
  fast.set_velocity([](const Vec3& x) { return Vec3{0.0, 0.0, 100.0 * std::sin(6.0 * x.x)}; });
  try {
    fast.advance(1.0);  // Courant number far above the limit
    FAIL() << "expected NumericalError";
  } catch (const NumericalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("diverged"), std::string::npos) << what;
    EXPECT_NE(what.find("cell ("), std::string::npos) << what;
  }
  std::vector<double> bad(64, 1.5);
  EXPECT_THROW(fast.initialise_fluid_fraction(bad), InputError);
}

}  // namespace
}  // namespace laden::fvm
