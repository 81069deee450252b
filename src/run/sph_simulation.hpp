// fluid.method = "sph" without solids: the weakly compressible SPH fluid
// alone as a run::Simulation, with the case analyses of the paper's SPH
// validation tests chosen by sph.analysis.kind. A case with solids runs in
// the coupled simulation (coupled_simulation.hpp) instead.
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

std::unique_ptr<Simulation> make_sph_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
