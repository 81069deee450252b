// The SPH fluid of a coupled case (docs/coupling.md) behind CoupledFluid: the
// WCSPH solver, the SPH-solid coupling (kernel sampling at the solids, the
// reaction eq:f_int_S-F spread with the sampling weights, eps_a of
// eq:fluid-fraction), the settling damping, the delayed body force, and the
// fluid-only companion run an analysis may compare with.
#pragma once
#include <memory>

#include "config.hpp"
#include "coupled_fluid.hpp"
#include "domain.hpp"

namespace laden::run {

struct SphCoupledOptions {
  bool fluid_only_reference = false;  // run a companion without solids until release
};

std::unique_ptr<CoupledFluid> make_sph_coupled_fluid(const Config& config, const Domain& domain,
                                                     const dem::ParticleStore& solids,
                                                     const SphCoupledOptions& options);

}  // namespace laden::run
