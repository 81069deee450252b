// The one simulation of spheres with or without a fluid (docs/architecture.md):
// the DEM, any fluid behind CoupledFluid (fluid.method = "sph" or "fvm"; none
// for "none"), the case analyses of the paper's coupled cases
// (coupling.analysis.kind, sph_dem_analysis.hpp) and the per-sphere records
// they read. One coupled step (docs/coupling.md, docs/fvm_coupling.md):
//   sample the fluid at the solids -> F_D, F_int -> the fluid's source (two-way)
//   -> DEM sub-steps with F_int (eq:sp_newton) -> eps of the moved solids
//   -> the fluid step,
// with the solids held until coupling.release_time and the fluid's body force
// from coupling.fluid_gravity_time. Without a fluid, the DEM steps alone.
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

// True when the case has [[solids.blocks]] or [[solids.spheres]].
bool case_has_solids(const Config& config);

// fluid.method "none", or "sph" / "fvm" with solids.
std::unique_ptr<Simulation> make_coupled_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
