#include "case_commands.hpp"

#include <omp.h>

#include <cstdlib>
#include <fstream>
#include <system_error>

#include <fmt/format.h>

#include "config.hpp"
#include "domain.hpp"
#include "errors.hpp"
#include "monitor_set.hpp"
#include "output_dir.hpp"
#include "parallel_setup.hpp"
#include "program.hpp"
#include "runner.hpp"
#include "simd_choice.hpp"

namespace fs = std::filesystem;

namespace laden::run {

namespace {

std::string case_name(const Config& config, const fs::path& file) {
  const auto& name = config.string("case.name");
  return name.empty() ? file.stem().string() : name;
}

// A folder of its own under the system's temporary folder, removed with
// everything in it when the object goes; nothing when not wanted.
class ScratchFolder {
 public:
  explicit ScratchFolder(bool wanted) {
    if (!wanted) return;
    std::string pattern = (fs::temp_directory_path() / "laden-rank-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a scratch folder in " + fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchFolder() {
    std::error_code ignored;
    if (!path_.empty()) fs::remove_all(path_, ignored);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

CaseCheck check_case(const CaseRequest& request, const std::function<void(const std::string&)>& say) {
  const Schema schema = full_schema();
  const Config config = Config::load(request.file, request.overrides, schema);
  const Domain domain = domain_from_config(config);
  CaseCheck check;
  check.memory = estimate_memory(config, domain);
  if (say) say(check.memory.text());
  refuse_when_too_big(check.memory, config);
  const auto registry = full_registry();
  io::OutputDir nowhere(fs::temp_directory_path() / "laden-check-unused");  // never written
  auto simulation = registry.make(config.string("fluid.method"), config, domain, nowhere);
  MonitorSet monitors(config, domain, nowhere, config.string("fluid.method"));  // writes nothing
  check.case_name = case_name(config, request.file);
  check.method = config.string("fluid.method");
  check.end_time = simulation->end_time();
  check.parameters = config.resolved();
  check.resolved_toml = config.resolved_toml();
  return check;
}

RunOutcome run_case(const RunRequest& request) {
  // From the start: a SIGINT or SIGTERM during the set-up is noted, and the run
  // stops after its start checkpoint instead of dying without one.
  const InterruptWatch interrupts;
  const Schema schema = full_schema();
  const Config config = Config::load(request.input.file, request.input.overrides, schema);
  const Domain domain = domain_from_config(config);
  const std::string name = case_name(config, request.input.file);
  const parallel::Communicator comm = parallel::Communicator::world();
  const auto decomposition = decomposition_from_config(config, domain);  // InputError before anything is written
  const fs::path requested = request.out.empty() ? fs::path("out") / name : request.out;
  // Rank 0 writes the run's files; the others write theirs (the same calls,
  // no data of their own) into a scratch folder removed at the end.
  const ScratchFolder scratch(comm.rank() > 0);
  const fs::path out_path = comm.rank() > 0 ? scratch.path() : requested;

  const fs::path& restart = request.restart;
  if (!restart.empty() && !fs::exists(restart))
    throw InputError(fmt::format("--restart {}: no such checkpoint file", restart.string()));
  if (!restart.empty() && fs::exists(out_path) && fs::equivalent(restart.parent_path(), out_path))
    throw InputError(fmt::format("--restart {}: the checkpoint lies in the output folder {}; expected a new --out "
                                 "folder for the continued run",
                                 restart.string(), out_path.string()));
  if (request.threads > 0) omp_set_num_threads(request.threads);
  const MemoryEstimate memory = estimate_memory(config, domain);
  refuse_when_too_big(memory, config);  // before anything is allocated

  const auto registry = full_registry();
  io::OutputDir out(out_path, comm.rank() == 0, requested);  // created on first write, after validation; rank 0 speaks
  auto simulation = registry.make(config.string("fluid.method"), config, domain, out);
  MonitorSet{config, domain, out, config.string("fluid.method")};  // bad [[monitors]]: exit 2, nothing written

  RunOptions run_options;
  run_options.case_name = name;
  run_options.version = request.version;
  run_options.threads = omp_get_max_threads();
  run_options.quiet = request.quiet || comm.rank() > 0;
  run_options.comm = comm;
  if (decomposition) run_options.processors = decomposition->grid.counts();
  run_options.interrupts = &interrupts;
  if (!restart.empty()) {
    run_options.restart = restart;
    // A checkpoint that is truncated, corrupted, of another format or of
    // another case is bad input: said before anything is written.
    open_restart_checkpoint(restart, config, name);
  }
  std::ofstream(out.file("case.resolved.toml")) << config.resolved_toml();
  const LaneWidths lanes = lane_widths_from_config(config);
  if (comm.mpi())
    out.log(fmt::format("{} MPI rank(s) as {} x {} x {}", comm.size(), run_options.processors[0],
                        run_options.processors[1], run_options.processors[2]),
            !run_options.quiet);
  out.log(fmt::format("laden {}: case '{}' from {}, {} thread(s), case.simd = {} ({} SPH lanes, {} DEM lanes), "
                      "output in {}",
                      request.version, name, request.input.file.string(), run_options.threads,
                      config.string("case.simd"), lanes.sph, lanes.dem, out_path.string()),
          !run_options.quiet);
  out.log(memory.text(), !run_options.quiet);
  return {run_to_end(*simulation, config, out, run_options), requested};
}

}  // namespace laden::run
