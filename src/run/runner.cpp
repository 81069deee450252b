#include "runner.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "case_identity.hpp"
#include "csv_writer.hpp"
#include "dem_state_io.hpp"
#include "errors.hpp"
#include "event_schedule.hpp"
#include "interrupt_watch.hpp"
#include "monitor_set.hpp"
#include "progress_text.hpp"
#include "simd_choice.hpp"
#include "vtk_writer.hpp"

namespace laden::run {

namespace {

using Clock = std::chrono::steady_clock;

nlohmann::json parameters_json(const Config& config) {
  nlohmann::json params = nlohmann::json::object();
  for (const auto& entry : config.resolved()) {
    const std::string& path = entry.first;  // a plain name: Clang 14 cannot capture a structured binding
    const auto& value = entry.second;
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, std::monostate>) {
          } else if constexpr (std::is_same_v<T, Vec3>) {
            params[path] = {v.x, v.y, v.z};
          } else if constexpr (std::is_same_v<T, std::vector<Vec3>>) {
            params[path] = nlohmann::json::array();
            for (const Vec3& x : v) params[path].push_back({x.x, x.y, x.z});
          } else {
            params[path] = v;
          }
        },
        value);
  }
  return params;
}

class RunLoop {
 public:
  RunLoop(Simulation& sim, const Config& config, io::OutputDir& out, const RunOptions& options)
      : sim_(sim), config_(config), out_(out), options_(options),
        monitors_(config, domain_from_config(config), out, config.string("fluid.method")),
        interrupts_(options.interrupts ? *options.interrupts : own_interrupts_.emplace()) {
    const double end = sim.end_time();
    series_.interval = config.real("case.series_interval") > 0 ? config.real("case.series_interval") : end / 500.0;
    frames_.interval = config.real("case.output_interval");
    checkpoints_.interval =
        config.real("case.checkpoint_interval") > 0 ? config.real("case.checkpoint_interval") : end / 10.0;
    progress_interval_ = config.real("case.progress_interval");
  }

  int run() {
    const auto start = Clock::now();
    // A checkpoint that does not fit is bad input (exit 2): the run has not started.
    if (options_.restart) restore(*options_.restart);
    // From here on every failure writes a failed summary: exit 3 for a
    // numerical failure, 1 for anything else (never 2).
    try {
      open_series();
      if (!options_.restart) {
        sample_series();
        write_frame();
        observe_monitors();
      }
      series_.advance_past(sim_.time());
      frames_.advance_past(sim_.time());
      checkpoints_.advance_past(sim_.time());
      // The state the run starts from: a run that fails before its first
      // checkpoint interval still leaves a good checkpoint to restart from.
      write_checkpoint();
      announce_next_checkpoint();

      const double t_start = sim_.time();
      const std::uint64_t steps_start = sim_.step_count();
      auto last_progress = start;
      bool frame_now = false;
      const double end = sim_.end_time();
      while (sim_.time() < end - 1e-12 * end && !sim_.done()) {
        if (signal_agreed()) return interrupted(start);
        sim_.advance();
        if (!std::isfinite(sim_.time()))
          throw NumericalError(fmt::format("simulated time became {} at step {}", sim_.time(), sim_.step_count()));
        watch_unconverged_solves();
        for (const auto& warning : sim_.take_warnings()) out_.log("warning: " + warning);
        sim_.observe(out_);
        observe_monitors();
        if (series_.due(sim_.time())) {
          sample_series();
          series_.advance_past(sim_.time());
        }
        frame_now = frames_.due(sim_.time());
        if (frame_now) {
          write_frame();
          frames_.advance_past(sim_.time());
        }
        if (checkpoints_.due(sim_.time())) {
          checkpoints_.advance_past(sim_.time());
          write_checkpoint();
          announce_next_checkpoint();
        }
        const auto now = Clock::now();
        if (std::chrono::duration<double>(now - last_progress).count() >= progress_interval_) {
          last_progress = now;
          progress(start, now, t_start, steps_start);
        }
      }
      if (!frame_now) write_frame();
      write_checkpoint();
      nlohmann::json results = nlohmann::json::object();
      sim_.finish(out_, results);
      monitors_.finish(results);
      if (const dem::ParticleStore* spheres = sim_.solid_particles())  // seeds another run ([[solids.file]])
        write_spheres_csv(out_.file("spheres_final.csv"), *spheres);
      series_file_->flush();
      progress(start, Clock::now(), t_start, steps_start);
      digest_ = state_digest();
      write_summary(start, "completed", nullptr, &results);
      return exit_code::ok;
    } catch (const NumericalError& e) {
      return fail(start, {exit_code::numerical_failure, "numerical", e.what()});
    } catch (const std::exception& e) {
      // An InputError here is a check that should have run before the start: internal.
      return fail(start, {exit_code::internal, "internal", e.what()});
    }
  }

 private:
  // A signal: on one rank, checked before every step; over ranks, they agree
  // on it every signal_check_steps steps (a collective each step would cost a
  // message per DEM step), all at the same step.
  bool signal_agreed() const {
    if (!options_.comm.distributed()) return interrupts_.received() != 0;
    if (sim_.step_count() % signal_check_steps != 0) return false;
    return options_.comm.any(interrupts_.received() != 0);
  }

  void announce_next_checkpoint() {
    const double t = checkpoints_.next * checkpoints_.interval;
    if (checkpoints_.interval > 0 && t < sim_.end_time()) sim_.schedule_stop(t);
  }

  void open_series() {
    auto columns = sim_.series_columns();
    columns.insert(columns.begin(), "t");
    if (sim_.unconverged_solves()) columns.push_back("unconverged_solves");
    series_file_ = std::make_unique<io::CsvWriter>(out_.file("series.csv"), columns);
  }

  void sample_series() {
    auto values = sim_.series_values();
    values.insert(values.begin(), sim_.time());
    if (const auto solves = sim_.unconverged_solves()) values.push_back(double(solves->total));
    series_file_->row(values);
  }

  void write_frame() {
    for (const auto& f : sim_.write_frame(out_, frame_)) {
      auto it = collections_.find(f.collection);
      if (it == collections_.end())
        it = collections_.emplace(f.collection, io::PvdCollection(out_.file(f.collection + ".pvd"))).first;
      it->second.add(sim_.time(), f.relative_file);
    }
    ++frame_;
  }

  void write_checkpoint() {
    io::CheckpointWriter writer(out_.file("checkpoint.bin"), case_identity(config_));
    writer.tag("laden-checkpoint");
    writer.text(options_.case_name);
    writer.value(frame_);
    writer.value(series_.next);
    writer.value(frames_.next);
    writer.value(checkpoints_.next);
    writer.tag("monitors");  // before the state: the simulations end theirs in different ways
    monitors_.save(writer);
    sim_.save(writer);
    writer.commit();
    checkpoint_time_ = sim_.time();
    checkpoint_step_ = sim_.step_count();
  }

  // FNV-1a digest of the simulation's saved state: two runs with the same digest
  // ended in bit-identical states (used by the restart test). Over the state
  // alone, framed as checkpoint format 1 framed it, so digests stay comparable
  // with those of earlier runs.
  std::string state_digest() {
    auto writer = io::CheckpointWriter::digest_only();
    sim_.save(writer);
    writer.commit();
    return fmt::format("{:016x}", writer.state_digest());
  }

  void restore(const std::filesystem::path& file) {
    io::CheckpointReader reader = open_restart_checkpoint(file, config_, options_.case_name);
    const RunPosition position = read_checkpoint_state(reader, monitors_, sim_);
    frame_ = position.frame;
    series_.next = position.series_next;
    frames_.next = position.frames_next;
    checkpoints_.next = position.checkpoints_next;
    out_.log(fmt::format("restarted from {} at t = {:.9g} s, step {}", file.string(), sim_.time(),
                         sim_.step_count()));
  }

  // The rows of the [[monitors]] due now; the fluid view is built only then.
  void observe_monitors() {
    if (!monitors_.due(sim_.time())) return;
    const auto fluid = sim_.fluid_fields();
    const auto walls = sim_.wall_loads();
    monitors_.observe(sim_.time(), fluid.get(), sim_.solid_particles(), walls ? &*walls : nullptr);
  }

  // Counts the linear solves that did not converge (FVM): a warning in the
  // log for each step that has one, the first max_logged_warnings of them.
  void watch_unconverged_solves() {
    const auto solves = sim_.unconverged_solves();
    if (!solves || solves->total == unconverged_seen_) return;
    unconverged_seen_ = solves->total;
    ++unconverged_warnings_;
    if (unconverged_warnings_ <= max_logged_warnings)
      out_.log(fmt::format("warning: step {}: {} (unconverged linear solves so far: {})", sim_.step_count(),
                           solves->last, solves->total));
    if (unconverged_warnings_ == max_logged_warnings)
      out_.log(fmt::format("warning: {} steps with unconverged solves; further ones are counted in series.csv "
                           "and summary.json (unconverged_solves), not logged",
                           max_logged_warnings));
  }

  struct Failure {
    int exit_code;
    std::string kind;  // "numerical", "internal" or "interrupted"
    std::string reason;
  };

  // SIGINT or SIGTERM: the step is finished; the state is saved as a
  // checkpoint to restart from, the summary says why the run stopped.
  int interrupted(Clock::time_point start) {
    const int signal = interrupts_.received() ? interrupts_.received() : 15;  // another rank's: SIGTERM
    const Failure stop{128 + signal, "interrupted", fmt::format("{} at t = {:.9g} s, step {}", InterruptWatch::name(signal),
                                                                sim_.time(), sim_.step_count())};
    series_file_->flush();
    monitors_.flush();
    write_checkpoint();
    if (checkpoint_step_)
      out_.log(fmt::format("interrupted by {}; checkpoint {} (t = {:.9g} s, step {}); continue with --restart",
                           InterruptWatch::name(signal), out_.file("checkpoint.bin").string(), *checkpoint_time_,
                           *checkpoint_step_));
    write_summary(start, "interrupted", &stop, nullptr);
    return stop.exit_code;
  }

  int fail(Clock::time_point start, const Failure& failure) {
    if (series_file_) series_file_->flush();
    monitors_.flush();
    out_.log(fmt::format("{} failure at t = {:.6g} s, step {}: {}", failure.kind, sim_.time(), sim_.step_count(),
                         failure.reason));
    if (checkpoint_step_)
      out_.log(fmt::format("the last good checkpoint is {} (t = {:.9g} s, step {})",
                           out_.file("checkpoint.bin").string(), *checkpoint_time_, *checkpoint_step_));
    else
      out_.log("no checkpoint was written");
    try {
      write_summary(start, "failed", &failure, nullptr);
    } catch (const std::exception& e) {
      out_.log(std::string("could not write summary.json: ") + e.what());
    }
    return failure.exit_code;
  }

  void progress(Clock::time_point start, Clock::time_point now, double t_start, std::uint64_t steps_start) {
    const double wall = std::chrono::duration<double>(now - start).count();
    const double done = sim_.time() - t_start;
    const double remaining = sim_.end_time() - sim_.time();
    const double eta = done > 0 ? wall * remaining / done : NAN;
    const double rate = wall > 0 ? (sim_.step_count() - steps_start) / wall : 0.0;
    out_.log(fmt::format("t = {:.5g} / {:.5g} s ({:5.1f}%)  {:.0f} steps/s  elapsed {}  ETA {}", sim_.time(),
                         sim_.end_time(), 100.0 * sim_.time() / sim_.end_time(), rate, clock_text(wall),
                         clock_text(eta)),
             !options_.quiet);
  }

  void write_summary(Clock::time_point start, const std::string& status, const Failure* failure,
                     const nlohmann::json* results) {
    nlohmann::json summary;
    summary["case"] = options_.case_name;
    summary["status"] = status;
    if (failure) {
      summary["reason"] = failure->reason;
      if (failure->kind == "interrupted")
        summary["signal"] = failure->reason.substr(0, failure->reason.find(' '));
      else
        summary["failure"] = failure->kind;
      summary["exit_code"] = failure->exit_code;
      if (checkpoint_step_)
        summary["checkpoint"] = {{"file", "checkpoint.bin"}, {"time", *checkpoint_time_}, {"step", *checkpoint_step_}};
    }
    summary["laden_version"] = options_.version;
    summary["fluid_method"] = config_.string("fluid.method");
    summary["threads"] = options_.threads;  // per rank
    summary["ranks"] = options_.comm.size();
    summary["processors"] = options_.processors;
    if (const auto lanes = lane_widths(config_.string("case.simd"), this_processor()))  // what case.simd ran
      summary["simd_lanes"] = {{"sph", lanes->sph}, {"dem", lanes->dem}};
    summary["time"] = sim_.time();
    summary["steps"] = sim_.step_count();
    summary["wall_time_s"] = std::chrono::duration<double>(Clock::now() - start).count();
    if (options_.restart) summary["restarted_from"] = options_.restart->string();
    if (const auto solves = sim_.unconverged_solves()) summary["unconverged_solves"] = solves->total;
    if (!digest_.empty()) summary["state_digest"] = digest_;
    summary["results"] = results ? *results : nlohmann::json::object();
    summary["parameters"] = parameters_json(config_);
    // Written aside and renamed over the old one: a kill never leaves half a summary.
    const auto file = out_.file("summary.json");
    auto temporary = file;
    temporary += ".tmp";
    {
      std::ofstream stream(temporary);
      stream << summary.dump(2) << '\n';
      if (!stream.flush()) throw std::runtime_error("cannot write " + temporary.string());
    }
    std::filesystem::rename(temporary, file);
  }

  Simulation& sim_;
  const Config& config_;
  io::OutputDir& out_;
  const RunOptions& options_;
  MonitorSet monitors_;
  std::optional<InterruptWatch> own_interrupts_;  // when the caller installed none
  const InterruptWatch& interrupts_;
  EventSchedule series_, frames_, checkpoints_;
  double progress_interval_ = 2.0;
  int frame_ = 0;
  std::string digest_;
  std::optional<double> checkpoint_time_;  // of the last checkpoint written
  std::optional<std::uint64_t> checkpoint_step_;
  static constexpr int max_logged_warnings = 20;
  static constexpr std::uint64_t signal_check_steps = 64;
  std::uint64_t unconverged_seen_ = 0;
  int unconverged_warnings_ = 0;
  std::unique_ptr<io::CsvWriter> series_file_;
  std::map<std::string, io::PvdCollection> collections_;
};

}  // namespace

io::CheckpointReader open_restart_checkpoint(const std::filesystem::path& file, const Config& config,
                                             const std::string& case_name) {
  io::CheckpointReader reader(file);  // truncated, corrupted, another format version
  reader.tag("laden-checkpoint");
  const std::string name = reader.text();
  if (name != case_name)
    throw InputError(fmt::format("--restart {}: checkpoint of case '{}', expected '{}'", file.string(), name,
                                 case_name));
  const std::string identity = case_identity(config);
  io::Fnv1a64 hash;
  hash.add(identity.data(), identity.size());
  if (reader.identity_hash() != hash.value()) {
    const auto differences = identity_differences(reader.identity(), identity);
    throw InputError(fmt::format(
        "--restart {}: the checkpoint is of another case (identity {:016x}, this case {:016x}): {}; only "
        "run-control keys ({}) may differ on a restart",
        file.string(), reader.identity_hash(), hash.value(),
        differences.empty() ? std::string("its keys differ") : fmt::format("{}", fmt::join(differences, ", ")),
        fmt::join(run_control_keys(), ", ")));
  }
  return reader;
}

RunPosition read_checkpoint_state(io::CheckpointReader& reader, MonitorSet& monitors, Simulation& simulation) {
  RunPosition position;
  position.frame = reader.value<int>();
  position.series_next = reader.value<std::uint64_t>();
  position.frames_next = reader.value<std::uint64_t>();
  position.checkpoints_next = reader.value<std::uint64_t>();
  reader.tag("monitors");
  monitors.load(reader);
  simulation.load(reader);
  reader.tag("end");
  return position;
}

int run_to_end(Simulation& simulation, const Config& config, io::OutputDir& out, const RunOptions& options) {
  RunLoop loop(simulation, config, out, options);
  return loop.run();
}

}  // namespace laden::run
