// Checkpoint of the FVM fluid: every array of fvm::FlowState as raw doubles,
// so a resumed run is bit-for-bit the uninterrupted one.
#pragma once
#include "checkpoint.hpp"
#include "fvm_solver.hpp"

namespace laden::run {

void save_fvm_state(io::CheckpointWriter& out, const fvm::FvmSolver& solver);
// InputError when the checkpoint does not fit the solver's grid.
void load_fvm_state(io::CheckpointReader& in, fvm::FvmSolver& solver);

}  // namespace laden::run
