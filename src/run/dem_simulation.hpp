// fluid.method = "none": the DEM alone (spheres, clumps, walls, periodic
// sides, ramped gravity) as a run::Simulation. series.csv holds energies,
// speeds, contacts and bed heights; VTK frames hold the spheres; checkpoints
// hold every piece of solver state, so a restart continues bit for bit.
#pragma once
#include <memory>

#include "dem_solver.hpp"
#include "simulation.hpp"

namespace laden::run {

// Declares every solids.* and dem.* key (see src/dem/dem_setup.cpp).
void declare_dem_keys(Schema& schema);

std::unique_ptr<Simulation> make_dem_simulation(const Config& config, const Domain& domain, io::OutputDir& out);

// Checkpoint of a DEM solver, reusable by the coupled simulations. load throws
// InputError when the checkpoint's sphere count differs from the case.
void save_dem_state(io::CheckpointWriter& out, const dem::DemSolver& solver);
void load_dem_state(io::CheckpointReader& in, dem::DemSolver& solver);

// VTK frame of the spheres: radius, id, clump, fixed, velocity, angular velocity, force.
FrameFile write_dem_frame(io::OutputDir& out, int frame, const dem::DemSolver& solver);

}  // namespace laden::run
