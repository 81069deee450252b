// fluid.method = "sph": the weakly compressible SPH fluid (alone, until the
// coupling adds solids) as a run::Simulation, with the case analyses of the
// paper's SPH validation tests chosen by sph.analysis.kind.
#pragma once
#include <memory>

#include "simulation.hpp"

namespace laden::run {

// Declares every sph.* key (method parameters, fill boxes, cylinders,
// settling, guards, analyses). Reads, never declares, case.* and fluid.*.
void declare_sph_keys(Schema& schema);

std::unique_ptr<Simulation> make_sph_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

}  // namespace laden::run
