// fvm.momentum_exchange = "drag_share" (FvmSolidCoupling::set_drag_share_source):
// the cells hold the drag share the spheres felt, so over the grid
// sum_c V_c S_c = -sum_i F_D,i / eps_i and sum_c V_c K_c = sum_i beta_i / eps_i,
// worked out here from each sphere's own F_D, beta and eps_i (the solver
// scales both by eps_f on the faces); with either mapping.
#include <gtest/gtest.h>

#include "drag_ergun_wen_yu.hpp"
#include "fvm_solid_coupling.hpp"

namespace laden::coupling {
namespace {

void check_drag_share(PorosityMapping mapping) {
  std::array<fvm::BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = fvm::FaceKind::periodic;
  for (int f = 2; f < 6; ++f) faces[f].kind = fvm::FaceKind::no_slip;
  const fvm::Grid grid(Vec3{}, Vec3{0.05, 0.05, 0.1}, {5, 5, 10}, faces);
  dem::ParticleStore solids;
  const Vec3 positions[] = {{0.001, 0.02, 0.011}, {0.025, 0.049, 0.05}, {0.03, 0.03, 0.097}, {0.026, 0.047, 0.052}};
  for (int i = 0; i < 4; ++i) {
    dem::SphereSpec spec;
    spec.position = positions[i];
    spec.velocity = Vec3{0.01 * i, 0.02, -0.05};
    spec.radius = 0.002;
    spec.density = 2500.0;
    solids.add(spec);
  }
  fvm::FvmSettings settings;
  fvm::FvmSolver fluid(grid, settings);  // at rest: each sphere's F_D = beta (0 - v)
  PorosityMappingSettings porosity;
  porosity.mapping = mapping;
  porosity.half_width = Vec3{grid.h(0), grid.h(1), grid.h(2)};
  FvmSolidCoupling coupling(grid, porosity, fvm::VelocitySampling::cell, std::make_unique<ErgunWenYuDrag>(), 1000.0,
                            1e-3);
  coupling.set_drag_share_source(true);
  coupling.update_fluid_fraction(solids);
  fluid.initialise_fluid_fraction(coupling.fluid_fraction());
  coupling.sample(fluid, solids, Vec3{0.0, 0.0, -9.81});

  Vec3 expected_force;
  double expected_k = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const SolidInteraction& s = coupling.interactions()[i];
    const double eps = s.fluid.fluid_fraction;
    ASSERT_LT(eps, 1.0);
    // F_D = beta (u_f - v) with the fluid at rest: beta from the drag itself.
    const double beta = s.drag.z / (s.fluid.fluid_velocity.z - solids.velocity[i].z);
    expected_force -= s.drag / eps;
    expected_k += beta / eps;
  }
  std::vector<Vec3> S;
  std::vector<double> K;
  coupling.momentum_source(S, K);
  Vec3 received;
  double k = 0.0;
  for (std::size_t c = 0; c < S.size(); ++c) received += grid.cell_volume() * S[c], k += grid.cell_volume() * K[c];
  EXPECT_LT(norm(received - expected_force) / norm(expected_force), 1e-12);
  EXPECT_NEAR(k, expected_k, 1e-12 * expected_k);
  // Not the cell average's -sum F_D: the 1 / eps_i shares (eps_i < 1) make it larger.
  EXPECT_GT(norm(received), (1.0 + 1e-4) * norm(coupling.total_drag()));
}

TEST(FvmDragShareSource, TheCellsHoldTheDragShareWithTheTransferGrid) { check_drag_share(PorosityMapping::transfer_grid); }
TEST(FvmDragShareSource, TheCellsHoldTheDragShareWithTheSmoothedMapping) { check_drag_share(PorosityMapping::smoothed); }

}  // namespace
}  // namespace laden::coupling
