// The run loop: advance, sample series.csv, write VTK frames and checkpoints,
// print progress with an ETA, and finish with summary.json.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "communicator.hpp"
#include "interrupt_watch.hpp"
#include "monitor_set.hpp"
#include "simulation.hpp"

namespace laden::run {

struct RunOptions {
  std::string case_name;
  std::string version;
  int threads = 1;
  std::optional<std::filesystem::path> restart;  // checkpoint to continue from
  bool quiet = false;                            // no progress lines on stdout
  // Installed by the caller before the case is set up, so a signal during the
  // set-up is noted too (the run then stops after its start checkpoint); when
  // null, the run loop installs its own.
  const InterruptWatch* interrupts = nullptr;
  // The ranks of an MPI run: every rank runs the loop, in step, and agrees
  // each step on a signal; rank 0 writes the files (its checkpoint holds
  // every rank's state, gathered).
  parallel::Communicator comm;
  std::array<int, 3> processors{1, 1, 1};
};

// Runs to the end time. Returns an exit code: ok; numerical_failure after a
// NumericalError, internal after any other error once the run has started
// (both write summary.json with status "failed", the reason and the exit code,
// and leave the last good checkpoint, at the latest the one of the start).
// Throws InputError, before anything is run, for a checkpoint that does not fit.
int run_to_end(Simulation& simulation, const Config& config, io::OutputDir& out, const RunOptions& options);

// Where a run stands in its output schedule, as a checkpoint keeps it.
struct RunPosition {
  int frame = 0;
  std::uint64_t series_next = 0, frames_next = 0, checkpoints_next = 0;
};

// Reads the rest of a checkpoint opened by open_restart_checkpoint: the run's
// position, the monitors and the simulation's state, to the "end" section.
// InputError when a section does not fit (the fuzz target feeds it anything).
RunPosition read_checkpoint_state(io::CheckpointReader& reader, MonitorSet& monitors, Simulation& simulation);

// Opens a checkpoint to continue `config` from and reads its run header up to
// the case name: InputError when it is truncated, corrupted, of another format
// version, of another case name or of another case (identity: case_identity).
io::CheckpointReader open_restart_checkpoint(const std::filesystem::path& file, const Config& config,
                                             const std::string& case_name);

}  // namespace laden::run
