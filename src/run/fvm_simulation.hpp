// fluid.method = "fvm": the FVM fluid of model A (eq:continuity,
// eq:fvm_momentum) as a run::Simulation; alone for now, optionally with a
// fixed porous zone (spheres at rest, uniform eps, drag from coupling.drag)
// for the porous-medium test. A case with solids runs in the coupled
// simulation (coupled_simulation.hpp) instead.
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

std::unique_ptr<Simulation> make_fvm_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
