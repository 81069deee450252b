// The rank grid of a run started by mpirun (parallel.processors, or chosen
// from the domain and the rank count), and what runs over ranks: the DEM
// alone (fluid.method = "none") and the SPH fluid alone; the FVM and the
// couplings run on one rank for now.
#pragma once
#include <optional>

#include "config.hpp"
#include "domain.hpp"
#include "sphere_exchange.hpp"

namespace laden::run {

// nullopt when the program was not started by mpirun. InputError (naming
// parallel.processors) for counts that are not whole, not positive or whose
// product is not the rank count, or ranks along z in 2D.
std::optional<dem::Decomposition> decomposition_from_config(const Config& config, const Domain& domain);

}  // namespace laden::run
