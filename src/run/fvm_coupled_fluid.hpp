// The FVM fluid of model A (eq:continuity, eq:fvm_momentum) in a coupled
// case (docs/fvm_coupling.md) behind CoupledFluid: the grid solver, the
// porosity mapping (transfer grid or smoothed kernel), eps_i and u_f,i of the
// cell at each sphere (fvm.velocity_sampling), and the cell source
// f_int = sum F_D / V_c split into S - K u (two-way). The fluid is at rest,
// without body force, until coupling.fluid_gravity_time; the fluid fraction
// changes only while the solids move. The records the mesh-based side keeps
// for the paper's analyses (fvm_dem_case_records.hpp) live here too.
#pragma once
#include <memory>

#include "config.hpp"
#include "coupled_fluid.hpp"
#include "domain.hpp"
#include "sph_dem_analysis.hpp"

namespace laden::run {

struct FvmCoupledOptions {
  bool movable_solids = false;
  FvmCaseRecords records = FvmCaseRecords::none;
};

std::unique_ptr<CoupledFluid> make_fvm_coupled_fluid(const Config& config, const Domain& domain,
                                                     const dem::ParticleStore& solids,
                                                     const FvmCoupledOptions& options);

}  // namespace laden::run
