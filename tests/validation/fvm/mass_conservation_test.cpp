// Mass conservation of model A (eq:continuity): after every step the discrete
// residual d(eps)/dt + div(eps u) stays below 1e-8 relative, with a fixed
// and with a time-varying eps field (a dense blob moving through the box),
// gravity, a moving lid and an open (fixed-pressure) top.
#include <gtest/gtest.h>

#include <cmath>

#include "fvm_solver.hpp"

namespace laden::fvm {
namespace {

std::vector<double> blob(const Grid& grid, const Vec3& centre, double radius, double depth) {
  std::vector<double> eps(grid.cell_count());
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) {
        const Vec3 d = grid.cell_centre(i, j, k) - centre;
        eps[grid.cell_id(i, j, k)] = 1.0 - depth * std::exp(-norm2(d) / (radius * radius));
      }
  return eps;
}

Grid open_top_box() {
  std::array<BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = FaceKind::periodic;  // x
  faces[2].kind = FaceKind::no_slip;                   // y lo
  faces[3].kind = FaceKind::free_slip;                 // y hi
  faces[4].kind = FaceKind::no_slip;                   // z lo: bottom
  faces[5].kind = FaceKind::open;                      // z hi: fixed pressure
  faces[2].wall_velocity = Vec3{0.05, 0.0, 0.0};       // a sliding wall drives a shear flow
  // The paper's anisotropic cells 0.0143 x 0.0143 x 0.0202 m.
  return Grid(Vec3{}, Vec3{8 * 0.0143, 6 * 0.0143, 10 * 0.0202}, {8, 6, 10}, faces);
}

TEST(MassConservation, MovingPorosityBlobWithOpenTop) {
  FvmSettings settings;
  settings.gravity = Vec3{0.0, 0.0, -9.81};
  settings.pressure.tolerance = 1e-13;
  FvmSolver solver(open_top_box(), settings);
  const Grid& grid = solver.grid();
  Vec3 centre{0.06, 0.04, 0.16};
  const Vec3 velocity{0.01, 0.0, -0.05};  // the blob settles and drifts
  solver.initialise_fluid_fraction(blob(grid, centre, 0.03, 0.4));
  double worst = 0.0, eps_change = 0.0;
  for (int step = 0; step < 40; ++step) {
    const double dt = std::min(solver.stable_time_step(), 0.01);
    centre += dt * velocity;
    const auto eps = blob(grid, centre, 0.03, 0.4);
    eps_change = std::max(eps_change, std::abs(eps[grid.cell_id(4, 3, 6)] - solver.fluid_fraction(4, 3, 6)));
    solver.set_fluid_fraction(eps);
    solver.advance(dt);
    worst = std::max(worst, solver.continuity_residual());
    ASSERT_LT(solver.continuity_residual(), 1e-8) << "step " << step;
  }
  std::printf("moving eps blob: max relative continuity residual %.2e over 40 steps (t = %.3f s)\n", worst,
              solver.time());
  EXPECT_GT(eps_change, 1e-4);       // eps did change in time
  EXPECT_GT(solver.max_speed(), 1e-3);  // and the fluid moved
}

TEST(MassConservation, FixedPorosityClosedPeriodicBox) {
  std::array<BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = FaceKind::periodic;
  faces[2].kind = faces[3].kind = FaceKind::periodic;
  faces[4].kind = FaceKind::no_slip;
  faces[5].kind = FaceKind::no_slip;
  faces[5].wall_velocity = Vec3{0.1, 0.02, 0.0};
  FvmSettings settings;
  settings.gravity = Vec3{0.5, 0.0, -9.81};
  settings.pressure.tolerance = 1e-13;
  FvmSolver solver(Grid(Vec3{}, Vec3{0.1, 0.08, 0.12}, {10, 8, 12}, faces), settings);
  solver.initialise_fluid_fraction(blob(solver.grid(), Vec3{0.05, 0.04, 0.06}, 0.03, 0.5));
  double worst = 0.0;
  for (int step = 0; step < 40; ++step) {
    solver.advance(std::min(solver.stable_time_step(), 0.01));
    worst = std::max(worst, solver.continuity_residual());
    ASSERT_LT(solver.continuity_residual(), 1e-8) << "step " << step;
  }
  std::printf("fixed eps, closed periodic box: max relative continuity residual %.2e\n", worst);
  EXPECT_GT(solver.max_speed(), 1e-3);
}

}  // namespace
}  // namespace laden::fvm
