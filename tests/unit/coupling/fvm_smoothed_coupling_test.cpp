// FvmSolidCoupling with the smoothed mapping: the volume of the spheres and
// the drag the fluid receives are both kept in total (the same kernel
// weights spread eps and f_int), for either mapping.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drag_di_felice.hpp"
#include "fvm_solid_coupling.hpp"

namespace laden::coupling {
namespace {

struct Setup {
  fvm::Grid grid;
  dem::ParticleStore solids;
};

Setup settling_grid_with_spheres() {
  std::array<fvm::BoundaryFace, 6> faces;
  faces[0].kind = faces[1].kind = faces[2].kind = faces[3].kind = fvm::FaceKind::periodic;
  faces[4].kind = fvm::FaceKind::no_slip;
  faces[5].kind = fvm::FaceKind::open;
  Setup s{fvm::Grid(Vec3{}, Vec3{0.11193, 0.11193, 0.2834}, {7, 7, 18}, faces), {}};
  // Spheres across periodic faces, next to the bottom wall and the open top (inside the box), moving.
  const Vec3 positions[] = {{0.001, 0.05, 0.0021}, {0.111, 0.111, 0.2812}, {0.056, 0.0005, 0.15}, {0.032, 0.08, 0.0157}};
  for (int i = 0; i < 4; ++i) {
    dem::SphereSpec spec;
    spec.position = positions[i];
    spec.velocity = Vec3{0.01 * i, -0.02, -0.05};
    spec.radius = 0.002;
    spec.density = 1200.0;
    s.solids.add(spec);
  }
  return s;
}

void check_totals(PorosityMapping mapping) {
  Setup s = settling_grid_with_spheres();
  fvm::FvmSettings settings;
  fvm::FvmSolver fluid(s.grid, settings);  // at rest
  PorosityMappingSettings porosity;
  porosity.mapping = mapping;
  porosity.half_width = Vec3{s.grid.h(0), s.grid.h(1), s.grid.h(2)};
  FvmSolidCoupling coupling(s.grid, porosity, fvm::VelocitySampling::cell, std::make_unique<DiFeliceDrag>(), 1000.0,
                            1e-3);
  coupling.update_fluid_fraction(s.solids);
  fluid.initialise_fluid_fraction(coupling.fluid_fraction());
  coupling.sample(fluid, s.solids, Vec3{0.0, 0.0, -9.81});

  const double exact = 4.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(0.002, 3);
  const double volume_error = std::abs(coupling.total_solid_volume() - exact) / exact;
  // The fluid is at rest, so u = 0 in -f_int = S - K u: the fluid receives sum_c V_c S_c = -sum_i F_D,i.
  std::vector<Vec3> S;
  std::vector<double> K;
  coupling.momentum_source(S, K);
  Vec3 received;
  for (const Vec3& f : S) received += s.grid.cell_volume() * f;
  const Vec3 drag = coupling.total_drag();
  const double force_error = norm(received + drag) / norm(drag);
  std::printf("%s: solid volume error %.2e, fluid force + total drag %.2e relative\n",
              mapping == PorosityMapping::smoothed ? "smoothed" : "transfer grid", volume_error, force_error);
  EXPECT_LT(force_error, 1e-12);
  if (mapping == PorosityMapping::smoothed) EXPECT_LT(volume_error, 1e-12);
  else EXPECT_LT(volume_error, 5e-3);  // sub-cell counting (40^3 per cell)
  for (const auto& sample : coupling.samples()) {
    EXPECT_GT(sample.fluid_fraction, 0.9);
    EXPECT_LT(sample.fluid_fraction, 1.0);
  }
}

TEST(FvmSmoothedCoupling, SolidVolumeAndDragAreKeptWithTheSmoothedMapping) { check_totals(PorosityMapping::smoothed); }
TEST(FvmSmoothedCoupling, SolidVolumeAndDragAreKeptWithTheTransferGrid) { check_totals(PorosityMapping::transfer_grid); }

}  // namespace
}  // namespace laden::coupling
