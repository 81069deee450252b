// Mass conservation with moving particles (issue 5): spheres settle through
// the paper's 7 x 7 x 16 grid; each step the transfer grid (40^3 sub-cells)
// gives eps^{n+1}, and the discrete d(eps)/dt + div(eps u) stays below 1e-8
// relative after every step. Periodic sides, a bottom wall, an open top.
#include <gtest/gtest.h>

#include <cmath>

#include "fvm_solver.hpp"
#include "porosity_transfer_grid.hpp"

namespace laden {
namespace {

TEST(FvmMovingSpheres, ContinuityHoldsWhileTheTransferGridChangesEps) {
  const Vec3 hi{0.11193, 0.11193, 0.256};
  const std::array<int, 3> cells{7, 7, 16};
  std::array<fvm::BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = faces[2].kind = faces[3].kind = fvm::FaceKind::periodic;
  faces[4].kind = fvm::FaceKind::no_slip;
  faces[5].kind = fvm::FaceKind::open;
  fvm::FvmSettings settings;
  settings.gravity = Vec3{0.0, 0.0, -9.81};
  settings.pressure.tolerance = 1e-13;
  fvm::FvmSolver solver(fvm::Grid(Vec3{}, hi, cells, faces), settings);
  coupling::PorosityTransferGrid transfer(Vec3{}, hi, cells, {true, true, false}, 40);

  // A 6 x 6 x 4 block of 4 mm spheres 5.33 mm apart, crossing cell faces, moving down and sideways.
  std::vector<Vec3> centres;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) centres.push_back({0.09 + i * 0.00533, 0.03 + j * 0.00533, 0.15 + k * 0.00533});
  const std::vector<double> radii(centres.size(), 0.002);
  const Vec3 block_velocity{0.02, 0.0, -0.1};
  std::vector<double> eps;
  transfer.compute(centres, radii, eps);
  solver.initialise_fluid_fraction(eps);

  double worst = 0.0, max_change = 0.0;
  for (int step = 0; step < 30; ++step) {
    const double dt = 0.005;
    for (auto& c : centres) c += dt * block_velocity;  // crosses the periodic x face too
    std::vector<double> next;
    transfer.compute(centres, radii, next);
    for (std::size_t c = 0; c < next.size(); ++c) max_change = std::max(max_change, std::abs(next[c] - eps[c]));
    eps = next;
    solver.set_fluid_fraction(eps);
    solver.advance(dt);
    worst = std::max(worst, solver.continuity_residual());
    ASSERT_LT(solver.continuity_residual(), 1e-8) << "step " << step;
  }
  std::printf("moving spheres: max relative continuity residual %.2e, largest eps change per step %.2e, "
              "max |u| %.3e m/s\n",
              worst, max_change, solver.max_speed());
  EXPECT_GT(max_change, 1e-3);
  EXPECT_GT(solver.max_speed(), 1e-4);  // the displaced fluid moves
}

}  // namespace
}  // namespace laden
