// 3D channel Poiseuille flow between two no-slip walls, driven by a body
// force, against the analytic profile u(y) = g y (H - y) / (2 nu).
// Issue 5: L2 error below 1% on a 16-cell-wide channel. Cells are anisotropic.
#include <gtest/gtest.h>

#include <cmath>

#include "fvm_solver.hpp"

namespace laden::fvm {
namespace {

struct ChannelResult {
  double l2_error = 0.0;
  double max_continuity = 0.0;
  int steps = 0;
};

// Flow along `flow`, walls normal to `wall`; the third axis is periodic or free-slip.
ChannelResult run_channel(int flow, int wall, FaceKind third_kind, ConvectionScheme scheme) {
  const double H = 1.0, nu = 1.0, g = 8.0;  // u_max = g H^2 / (8 nu) = 1
  std::array<int, 3> cells{};
  Vec3 hi;
  const int third = 3 - flow - wall;
  cells[flow] = 8;  hi[flow] = 2.0;
  cells[wall] = 16; hi[wall] = H;
  cells[third] = 4; hi[third] = 0.5;
  std::array<BoundaryFace, 6> faces;
  faces[2 * flow].kind = faces[2 * flow + 1].kind = FaceKind::periodic;
  faces[2 * wall].kind = faces[2 * wall + 1].kind = FaceKind::no_slip;
  faces[2 * third].kind = faces[2 * third + 1].kind = third_kind;
  FvmSettings settings;
  settings.density = 1.0;
  settings.viscosity = nu;
  settings.gravity[flow] = g;
  settings.convection = scheme;
  settings.pressure.tolerance = 1e-10;
  FvmSolver solver(Grid(Vec3{}, hi, cells, faces), settings);
  ChannelResult result;
  while (solver.time() < 3.0) {
    solver.advance(std::min(solver.stable_time_step(), 3.0 - solver.time() + 1e-12));
    result.max_continuity = std::max(result.max_continuity, solver.continuity_residual());
    ++result.steps;
  }
  double err2 = 0.0, ref2 = 0.0;
  const Grid& grid = solver.grid();
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) {
        const int pos[3] = {i, j, k};
        const double y = (pos[wall] + 0.5) * grid.h(wall);
        const double exact = g * y * (H - y) / (2.0 * nu);
        const double u = solver.face_velocity(flow, i, j, k);
        err2 += (u - exact) * (u - exact);
        ref2 += exact * exact;
        // The other components stay at rest.
        EXPECT_NEAR(solver.cell_velocity(i, j, k)[wall], 0.0, 1e-9);
        EXPECT_NEAR(solver.cell_velocity(i, j, k)[third], 0.0, 1e-9);
      }
  result.l2_error = std::sqrt(err2 / ref2);
  return result;
}

TEST(ChannelPoiseuille, XFlowBetweenYWallsPeriodicZ) {
  const auto r = run_channel(0, 1, FaceKind::periodic, ConvectionScheme::van_leer);
  RecordProperty("l2_error", std::to_string(r.l2_error));
  std::printf("x-flow between y walls: L2 error %.3e after %d steps, max continuity residual %.2e\n", r.l2_error,
              r.steps, r.max_continuity);
  EXPECT_LT(r.l2_error, 0.01);
  EXPECT_LT(r.max_continuity, 1e-8);
}

TEST(ChannelPoiseuille, ZFlowBetweenXWallsFreeSlipY) {
  const auto r = run_channel(2, 0, FaceKind::free_slip, ConvectionScheme::minmod);
  std::printf("z-flow between x walls, free-slip y: L2 error %.3e after %d steps\n", r.l2_error, r.steps);
  EXPECT_LT(r.l2_error, 0.01);
}

TEST(ChannelPoiseuille, YFlowBetweenZWalls) {
  const auto r = run_channel(1, 2, FaceKind::periodic, ConvectionScheme::van_leer);
  std::printf("y-flow between z walls: L2 error %.3e after %d steps\n", r.l2_error, r.steps);
  EXPECT_LT(r.l2_error, 0.01);
}

}  // namespace
}  // namespace laden::fvm
