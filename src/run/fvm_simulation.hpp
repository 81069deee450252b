// fluid.method = "fvm": the FVM fluid of model A (eq:continuity,
// eq:fvm_momentum) as a run::Simulation; alone for now, optionally with a
// fixed porous zone (spheres at rest, uniform eps, drag from coupling.drag)
// for the porous-medium test. The coupled cases will add DEM solids.
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

// Declares every fvm.* key and coupling.drag (coupling::declare_drag_keys,
// used by every method). Reads, never declares, case.* and fluid.*.
void declare_fvm_keys(Schema& schema);

std::unique_ptr<Simulation> make_fvm_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
