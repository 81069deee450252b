// fluid.method = "sph" with solids: the SPH fluid, the DEM and the coupling
// in one step loop (docs/coupling.md):
//   coupling.sample -> F_int -> feedback f_a (two-way) -> DEM sub-steps ->
//   eps_a from the moved solids -> fluid advance
// with solids held until coupling.release_time, the fluid body force from
// coupling.fluid_gravity_time, and the case analyses of the paper's three
// coupled cases (coupling.analysis.kind).
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

// Declares the coupling.* keys (mode, wall correction, release, fill,
// analyses). coupling.drag is declared with the drag registry; solids.*,
// dem.*, sph.* by their modules.
void declare_sph_dem_keys(Schema& schema);

// True when the case has [[solids.blocks]] or [[solids.spheres]].
bool case_has_solids(const Config& config);

std::unique_ptr<Simulation> make_sph_dem_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
