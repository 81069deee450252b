// Checkpoint of the SPH fluid: every particle array with the last rates and
// the neighbour list's reference positions, so a restart continues bit for bit.
#pragma once
#include "checkpoint.hpp"
#include "wcsph_solver.hpp"

namespace laden::run {

void save_fluid_state(io::CheckpointWriter& out, const sph::WcsphSolver& solver);
// Throws InputError when the checkpoint's particle count differs from the case.
void load_fluid_state(io::CheckpointReader& in, sph::WcsphSolver& solver);

}  // namespace laden::run
