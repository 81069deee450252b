// fluid.method = "fvm" with solids: the FVM fluid of model A (eq:continuity,
// eq:fvm_momentum), the DEM and the coupling in one step loop
// (docs/fvm_coupling.md). One step of dt:
//   1. at each solid: eps_i and u_f,i of its cell (fvm.velocity_sampling),
//      F_D (coupling.drag) and F_int = F_D / eps_i - V_i rho_f g;
//   2. DEM sub-steps over dt with F_int (eq:sp_newton), once released;
//   3. eps^{n+1} per cell from the transfer grid for the moved solids;
//   4. two-way: f_int = sum F_D / V_c as the momentum source and eps^{n+1}
//      (with d(eps)/dt) into the pressure equation; one-way: eps = 1, no source;
//   5. the fluid step.
// Solids are held until coupling.release_time; the fluid is at rest, without
// body force, until coupling.fluid_gravity_time. The case analyses are the
// SPH side's (coupling.analysis.kind, sph_dem_analysis.hpp), read through
// CoupledProbe, so series.csv and summary.json carry the same columns and keys.
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

std::unique_ptr<Simulation> make_fvm_dem_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
