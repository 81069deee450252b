// The builder that turns the solid phase's keys (solids.*: particles,
// generators, gravity) and the DEM method's (dem.*: contact model, time step,
// contact pair list) of a validated Config into a DemSolver; the keys are
// declared in src/run/solids_keys.cpp. Every fluid method uses the same
// builder, so the DEM is defined once.
#pragma once
#include <memory>

#include "config.hpp"
#include "dem_solver.hpp"
#include "domain.hpp"
#include "sphere_insertion.hpp"

namespace laden::dem {

// The pieces a solver is built from; exposed for tests and for drivers that
// adjust settings (e.g. the ambient density of a coupled run).
struct DemSetup {
  ContactModel model;
  SolverSettings settings;
  ParticleStore particles;
  double contact_time = 0.0;  // of the stiffest pair (the lightest spheres, poured ones included), s
  std::vector<PourSpec> pours;  // [[solids.insert]] with a rate: spheres added during the run
};

// True when the case has spheres: [[solids.blocks]], [[solids.spheres]],
// [[solids.file]] or [[solids.insert]].
bool case_has_spheres(const Config& config);

// Cross-key checks use config.fail (InputError with the key's location).
DemSetup setup_from_config(const Config& config, const Domain& domain);
// The solver with its SphereInserter when the case pours.
std::unique_ptr<DemSolver> make_solver(const Config& config, const Domain& domain,
                                       std::optional<Decomposition> decomposition = std::nullopt);

}  // namespace laden::dem
