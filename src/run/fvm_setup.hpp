// Building the FVM fluid from a case: grid (fvm.cells on the shared
// container, up to fvm.grid_hi if set), solver settings (fluid.* physics, fvm.* method keys), initial
// fields and the optional fixed porous zone. Shared by the fluid-only
// simulation and, later, the coupled DEM-FVM one.
#pragma once
#include <memory>
#include <vector>

#include "config.hpp"
#include "domain.hpp"
#include "drag_law.hpp"
#include "fvm_solid_coupling.hpp"
#include "fvm_solver.hpp"

namespace laden::run {

fvm::Grid fvm_grid_from_config(const Config& config, const Domain& domain);
fvm::FvmSettings fvm_settings_from_config(const Config& config);
fvm::VelocitySampling fvm_velocity_sampling(const Config& config);
// fvm.porosity.* and fvm.subcells: how the solids' volume maps to eps (the kernel half-width defaults to h_a).
coupling::PorosityMappingSettings fvm_porosity_mapping_from_config(const Config& config, const fvm::Grid& grid);
// fvm.initial_velocity and the hydrostatic pressure, on a fresh solver.
void apply_fvm_initial_conditions(const Config& config, fvm::FvmSolver& solver);

// A porous medium fixed in space: spheres at rest packed to a uniform eps in
// the cells whose centre lies in [lo, hi]. Per unit volume there are
// (1 - eps) / V_sphere spheres, each with the drag F_D = beta (u - 0) of the
// chosen law, so the source of eq:fvm_momentum is -f_int = -K u with
// K = (1 - eps) beta / V_sphere, evaluated each step from the cell velocity.
struct PorousZone {
  std::vector<char> inside;  // per cell (compact)
  double fluid_fraction = 1.0;
  double sphere_diameter = 0.0;
  std::unique_ptr<coupling::DragLaw> drag;
  std::size_t cell_count = 0;

  // Implicit coefficient K per cell for the current velocity field.
  std::vector<double> implicit_coefficient(const fvm::FvmSolver& solver) const;
  // Mean interstitial velocity over the zone's cells.
  Vec3 mean_velocity(const fvm::FvmSolver& solver) const;
};

// nullptr when fvm.porous_zone.enabled is false; sets eps on the solver.
std::unique_ptr<PorousZone> make_porous_zone(const Config& config, fvm::FvmSolver& solver);

}  // namespace laden::run
