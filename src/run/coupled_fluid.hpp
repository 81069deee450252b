// What the coupled simulation (coupled_simulation.hpp) sees of a fluid
// method. SPH (sph_coupled_fluid.hpp) and FVM (fvm_coupled_fluid.hpp)
// implement it; the driver does everything they share. One coupled step of dt:
//   sample()                  eps_i and u_f,i at every solid, F_D and F_int
//                             (interaction_force.hpp, with the gravity acting now)
//   take_interaction_forces() two-way: each method turns the per-sphere forces
//                             into its own source (SPH: kernel distribution of
//                             eq:f_int_S-F; FVM: the cell source of eq:fvm_momentum)
//   (the driver's DEM sub-steps with F_int, eq:sp_newton; with the implicit
//   drag they come first, then replace_drag() and take_interaction_forces())
//   solids_moved()            eps of the fluid for the solids where they are now
//   advance()                 the fluid step to the step's end
// The remaining members read the fluid for the case analyses (CoupledProbe)
// and write its output and checkpoint sections.
#pragma once
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "checkpoint.hpp"
#include "drag_law.hpp"
#include "fluid_fields.hpp"
#include "interaction_force.hpp"
#include "output_dir.hpp"
#include "particle_store.hpp"
#include "simulation.hpp"
#include "sph_dem_analytic.hpp"

namespace laden::run {

class CoupledProbe;

class CoupledFluid {
 public:
  virtual ~CoupledFluid() = default;

  // Physics the driver and the analyses need.
  virtual FluidProperties properties() const = 0;  // rho_f, mu, |g|
  virtual const coupling::DragLaw& drag() const = 0;
  // Times the fluid needs a step to end on (end of its settling phase).
  virtual std::vector<double> stop_times() const { return {}; }

  // The largest stable step at time t (t: fluid inactive before the body
  // force starts, when a method may step over the rest).
  virtual double stable_time_step(double t) const = 0;
  // The fluid at every owned solid, then F_D and F_int with gravity_now.
  virtual void sample(const dem::ParticleStore& solids, const Vec3& gravity_now) = 0;
  // Per owned solid, by store index, of the last sample() (empty before the first).
  virtual const std::vector<coupling::SolidInteraction>& interactions() const = 0;
  virtual double sampled_fluid_fraction(std::size_t i) const = 0;
  // The forces of the last sample() as the fluid's source (two-way), before
  // anything moves; t is the step's start.
  virtual void take_interaction_forces(double t) = 0;
  // coupling.drag_integration = "implicit": the drag of each solid (by the
  // index of the last sample()) replaced by its mean over the DEM sub-steps,
  // before take_interaction_forces(), so the fluid receives what the solids felt.
  virtual void replace_drag(std::span<const Vec3> drag) = 0;
  // coupling.pressure_force = "gradient": each solid's pressure force from
  // grad p at it (by the index of the last sample()), after sample().
  virtual void use_pressure_gradient(std::span<const Vec3> gradient, const dem::ParticleStore& solids) = 0;
  // coupling.lift, coupling.added_mass: further forces on each solid (by the
  // index of the last sample()), after use_pressure_gradient(), before
  // take_interaction_forces(): on_solid joins F_int, unscaled is the same
  // force before the set-II share 1 / eps_i (interaction_force.hpp: add_force).
  // The fluid receives minus them as it receives the drag (SPH: -F_int; FVM:
  // -unscaled besides -F_D).
  virtual void add_forces(std::span<const Vec3> on_solid, std::span<const Vec3> unscaled) = 0;
  // The solids are where they will be at the step's end (moved: false when held).
  virtual void solids_moved(const dem::ParticleStore& solids, bool moved) = 0;
  // The fluid from t_start to t_end (dt = t_end - t_start); throws NumericalError.
  virtual void advance(double t_start, double t_end) = 0;
  // After every step, at time t.
  virtual void observe(const CoupledProbe& probe, double t) = 0;

  // A view of the fluid now (fluid_fields.hpp): velocity, fluid fraction,
  // pressure and its gradient at given positions, plane and box means; what
  // the monitors read.
  virtual std::unique_ptr<FluidFields> fields() const = 0;

  // Slab averages (CoupledProbe), the fluid-only companion's, and volumes.
  virtual Vec3 mean_fluid_velocity(int axis, double level, double thickness) const = 0;
  virtual double mean_pressure(int axis, double level, double thickness) const = 0;
  virtual double reference_mean_pressure(int axis, double level, double thickness) const = 0;
  virtual double reference_fluid_volume() const = 0;
  virtual double fluid_mass() const = 0;
  virtual double fluid_volume() const = 0;

  // Linear solves that ended above their tolerance (FVM); nullopt for a
  // method without linear solvers.
  virtual std::optional<UnconvergedSolves> unconverged_solves() const { return std::nullopt; }
  // Warnings raised since the last call (Simulation::take_warnings).
  virtual std::vector<std::string> take_warnings() { return {}; }

  // Output: series.csv columns after the driver's, the fluid's VTK frame.
  virtual std::vector<std::string> series_columns() const { return {}; }
  virtual std::vector<double> series_values() const { return {}; }
  virtual FrameFile write_frame(io::OutputDir& out, int frame) = 0;

  // Checkpoint, in the sections of the coupled state (coupled_simulation.cpp):
  // the name of the state, the fluid after the clock, the coupling's arrays
  // after "coupling", a companion after the per-sphere records, extra case
  // records after the analysis.
  virtual std::string checkpoint_name() const = 0;
  virtual void save_fluid(io::CheckpointWriter& out) const = 0;
  virtual void load_fluid(io::CheckpointReader& in) = 0;
  virtual void save_coupling(io::CheckpointWriter& out) const = 0;
  virtual void load_coupling(io::CheckpointReader& in) = 0;
  virtual void save_companion(io::CheckpointWriter&) const {}
  virtual void load_companion(io::CheckpointReader&) {}
  virtual void save_records(io::CheckpointWriter&) const {}
  virtual void load_records(io::CheckpointReader&) {}

  // Results of summary.json: before the analysis writes its own, and after
  // (records that read the analysis window).
  virtual void finish(io::OutputDir& out, nlohmann::json& results) = 0;
  virtual void finish_records(const CoupledProbe&, io::OutputDir&, nlohmann::json&) {}
};

}  // namespace laden::run
