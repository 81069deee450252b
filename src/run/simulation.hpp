// What the run loop drives. One implementation per fluid method ("none" for
// DEM alone, "sph", "fvm"), chosen by fluid.method through the registry.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkpoint.hpp"
#include "config.hpp"
#include "domain.hpp"
#include "fluid_fields.hpp"
#include "particle_store.hpp"
#include "wall_loads.hpp"
#include "output_dir.hpp"
#include "unconverged_solves.hpp"

namespace laden::run {

struct FrameFile {
  std::string collection;     // "particles" -> particles.pvd
  std::string relative_file;  // "vtk/particles_000012.vtp"
};

class Simulation {
 public:
  virtual ~Simulation() = default;
  virtual double time() const = 0;
  virtual double end_time() const = 0;
  virtual std::uint64_t step_count() const = 0;
  // One step (a fluid step with its DEM sub-steps). Throws NumericalError.
  virtual void advance() = 0;
  // The runner will checkpoint at time t: a simulation with a variable time
  // step ends a step exactly there, so a run restarted from that checkpoint is
  // bit for bit the run that went on. Fixed-step simulations may ignore it.
  virtual void schedule_stop(double /*t*/) {}
  // Columns of series.csv after "t", and the values now.
  virtual std::vector<std::string> series_columns() const = 0;
  virtual std::vector<double> series_values() const = 0;
  // Writes one VTK frame; the runner keeps the .pvd collections.
  virtual std::vector<FrameFile> write_frame(io::OutputDir& out, int frame) = 0;
  // True when the case has what it needs before end_time (a case analysis
  // may say so): the runner then ends the run as at end_time.
  virtual bool done() const { return false; }
  // Called after every step, for case analyses that sample at set times.
  virtual void observe(io::OutputDir&) {}
  // Linear solves that ended above their tolerance, for a method that has
  // linear solvers (FVM: the FvmSolver's unconverged_solves()); nullopt for one
  // without. The runner then adds the column unconverged_solves (the running
  // total) to series.csv and the total to summary.json, and logs a warning.
  virtual std::optional<UnconvergedSolves> unconverged_solves() const { return std::nullopt; }
  // Warnings raised since the last call (the SPH guard's fast-flow warning);
  // the runner logs each as "warning: ...".
  virtual std::vector<std::string> take_warnings() { return {}; }
  // What the case's [[monitors]] read (monitor_set.hpp): a view of the fluid
  // as it is now (nullptr without a fluid) and the spheres (nullptr without).
  virtual std::unique_ptr<FluidFields> fluid_fields() const { return nullptr; }
  virtual const dem::ParticleStore* solid_particles() const { return nullptr; }
  // and the loads the spheres put on the DEM walls (nullopt without a DEM).
  virtual std::optional<dem::WallLoads> wall_loads() const { return std::nullopt; }
  virtual void save(io::CheckpointWriter& out) const = 0;
  virtual void load(io::CheckpointReader& in) = 0;
  // Final results: writes profiles, fills the "results" object of summary.json.
  virtual void finish(io::OutputDir& out, nlohmann::json& results) = 0;
};

using SimulationFactory =
    std::function<std::unique_ptr<Simulation>(const Config&, const Domain&, io::OutputDir&)>;

// Maps fluid.method to a factory. Built by the program, passed down; no globals.
class SimulationRegistry {
 public:
  void add(const std::string& method, SimulationFactory factory) { factories_[method] = std::move(factory); }
  std::unique_ptr<Simulation> make(const std::string& method, const Config& config,
                                   const Domain& domain, io::OutputDir& out) const;
  std::vector<std::string> names() const;

 private:
  std::map<std::string, SimulationFactory> factories_;
};

}  // namespace laden::run
