#include "stop_times.hpp"
#include "sph_dem_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <fmt/format.h>

#include "coupling_keys.hpp"
#include "dem_setup.hpp"
#include "dem_simulation.hpp"
#include "errors.hpp"
#include "sph_checkpoint.hpp"
#include "sph_coupling.hpp"
#include "sph_dem_analysis.hpp"
#include "sph_dem_fill.hpp"
#include "sph_dem_probe.hpp"
#include "sph_setup.hpp"
#include "vtk_writer.hpp"

namespace laden::run {

void declare_sph_dem_keys(Schema& schema) {
  coupling::declare_coupling_keys(schema);
  declare_coupled_analysis_keys(schema);
}

bool case_has_solids(const Config& config) {
  return !config.tables("solids.blocks").empty() || !config.tables("solids.spheres").empty();
}

namespace {

double solid_volume_of(const dem::ParticleStore& p) {
  double v = 0.0;
  for (std::size_t i = 0; i < p.owned(); ++i) v += p.volume[i];
  return v;
}

class SphDemSimulation final : public Simulation, private CoupledProbe {
 public:
  SphDemSimulation(const Config& config, const Domain& domain)
      : domain_(domain),
        case_(sph_case_from_config(config, domain)),
        settings_(coupling::coupling_settings_from_config(config, case_.smoothing_length)),
        end_time_(config.real("case.end_time")),
        settling_duration_(config.real("sph.settling.duration")),
        damping_rate_(config.real("sph.settling.damping_rate")) {
    fluid_gravity_ = case_.gravity;
    if (settings_.fluid_gravity_time > 0.0) {
      // The body force enters as an external force from then on; the ghost
      // walls extrapolate pressure with the solver's gravity, so no wall may
      // face along gravity.
      for (const auto& w : case_.walls)
        if (std::abs(dot(w.normal, fluid_gravity_)) > 1e-12 * norm(fluid_gravity_))
          config.fail("coupling.fluid_gravity_time", "0 when a wall faces along fluid.gravity (wall " + w.name + ")");
      case_.parameters.rates.gravity = Vec3{};
    }

    dem::DemSetup setup = dem::setup_from_config(config, domain);
    setup.settings.ambient_density = case_.reference_density;  // eq:f_g_damping with rho_f
    bool movable = false;
    for (std::size_t i = 0; i < setup.particles.owned(); ++i) movable = movable || !setup.particles.fixed[i];
    movable_solids_ = movable;
    if (movable && norm(setup.settings.gravity - case_.gravity) > 1e-12 * norm(case_.gravity))
      config.fail("solids.gravity", "equal to fluid.gravity in a coupled case with moving solids");
    dem_ = std::make_unique<dem::DemSolver>(domain, std::move(setup.model), setup.settings, std::move(setup.particles));

    sph::FluidParticles fluid = settings_.fraction_matched_fill
                                    ? coupled_fluid_fill(config, domain, case_, CoupledFillOptions{true, 0.0})
                                    : std::move(case_.particles);
    case_.particles = sph::FluidParticles{};
    solver_ = std::make_unique<sph::WcsphSolver>(case_.parameters, case_.kernel, domain, case_.walls, std::move(fluid));

    auto drag = coupling::make_drag_law_registry().make(config.string("coupling.drag"), config);
    const sph::Kernel coupling_kernel =
        settings_.kernel.empty() ? case_.kernel
                                 : sph::make_kernel(settings_.kernel, case_.smoothing_length, domain.dimension);
    coupling_ = std::make_unique<coupling::SphSolidCoupling>(coupling_kernel, domain, settings_, std::move(drag),
                                                              case_.reference_density, case_.dynamic_viscosity);
    coupling_->update_fluid_fraction(solver_->particles(), dem_->particles());
    apply_fluid_fraction();
    solver_->initialize();
    solver_->check(0.0);
    by_id_eps_.assign(dem_->particles().owned(), 1.0);
    by_id_drag_.assign(dem_->particles().owned(), Vec3{});

    analysis_ = make_coupled_analysis(config, domain);
    if (analysis_ && analysis_->wants_fluid_only_reference()) {
      double area = 1.0;
      const int axis = gravity_axis(case_.gravity);
      for (int a = 0; a < domain.dimension; ++a)
        if (a != axis) area *= domain.length()[a];
      const double lowered = solid_volume_of(dem_->particles()) / area;
      reference_ = std::make_unique<sph::WcsphSolver>(
          case_.parameters, case_.kernel, domain, case_.walls,
          coupled_fluid_fill(config, domain, case_, CoupledFillOptions{false, lowered}));
      reference_->initialize();
    }
    for (double t : {settings_.release_time, settings_.fluid_gravity_time, settling_duration_})
      if (t > 0.0) stops_.add(t);
  }

  double time() const override { return time_; }
  double end_time() const override { return end_time_; }
  std::uint64_t step_count() const override { return steps_; }
  void schedule_stop(double t) override { stops_.add(t); }

  void advance() override {
    const double stable = solver_->stable_time_step();
    // Land exactly on release, gravity start, end of settling and checkpoints.
    const double target = stops_.step_end(time_, stable, end_time_);
    const double dt = target - time_;
    const bool settling = time_ < settling_duration_;
    const bool released = time_ >= settings_.release_time;
    const Vec3 g_now = time_ >= settings_.fluid_gravity_time ? fluid_gravity_ : Vec3{};
    const bool two_way = settings_.mode == coupling::CouplingMode::two_way;

    // Sample the fluid at the solids, interaction forces.
    coupling_->sample(solver_->particles(), dem_->particles(), g_now);
    record_samples();
    // Feedback to the fluid: eq:f_int_S-F (two-way) plus a delayed body force.
    auto& fluid = solver_->particles_for_coupling();
    if (two_way) coupling_->distribute(fluid);
    const bool delayed_gravity = settings_.fluid_gravity_time > 0.0 && time_ >= settings_.fluid_gravity_time;
    for (std::size_t a = 0; a < fluid.owned(); ++a) {
      Vec3 f = two_way ? coupling_->fluid_force()[a] : Vec3{};
      if (delayed_gravity) f += fluid.mass[a] * fluid_gravity_;
      fluid.external_force[a] = f;
    }
    // DEM sub-steps with F_int (eq:sp_newton); held solids do not move.
    if (released && movable_solids_) {
      auto& solids = dem_->particles();
      const auto& interaction = coupling_->interactions();
      for (std::size_t i = 0; i < solids.owned(); ++i) solids.external_force[i] = interaction[i].interaction;
      solids.external_force_active = true;
      substeps_ += dem_->advance(dt);
    }
    // The fluid sees the solids where they are now.
    coupling_->update_fluid_fraction(solver_->particles(), dem_->particles());
    apply_fluid_fraction();
    solver_->advance(dt);
    if (settling && damping_rate_ > 0.0) solver_->scale_velocities(1.0 / (1.0 + damping_rate_ * dt));
    time_ = target;
    ++steps_;
    last_dt_ = dt;
    solver_->check(time_);
    advance_reference(settling);
  }

  std::vector<std::string> series_columns() const override {
    if (analysis_) return analysis_->series_columns();
    return {"dt", "solid_velocity_x", "solid_velocity_y", "solid_velocity_z", "mean_solid_fluid_fraction"};
  }

  std::vector<double> series_values() const override {
    if (analysis_) return analysis_->series_values(*this);
    const auto& p = dem_->particles();
    Vec3 v;
    double eps = 0.0;
    for (std::size_t i = 0; i < p.owned(); ++i) v += p.velocity[i], eps += by_id_eps_[p.id[i]];
    const double n = std::max<double>(1.0, p.owned());
    return {last_dt_, v.x / n, v.y / n, v.z / n, eps / n};
  }

  std::vector<FrameFile> write_frame(io::OutputDir& out, int frame) override {
    const auto& p = solver_->particles();
    const std::size_t n = p.owned();
    std::vector<Vec3> points(p.position.begin(), p.position.begin() + n);
    std::vector<io::ScalarField> scalars{{"density", {}}, {"pressure", {}}, {"eps", {}}};
    const auto& eps = coupling_->fluid_fraction();
    for (std::size_t a = 0; a < n; ++a) {
      scalars[0].values.push_back(p.density[a]);
      scalars[1].values.push_back(p.pressure[a]);
      scalars[2].values.push_back(a < eps.size() ? eps[a] : 1.0);
    }
    std::vector<io::VectorField> vectors{{"velocity", {p.velocity.begin(), p.velocity.begin() + n}},
                                         {"interaction_force", {p.external_force.begin(), p.external_force.begin() + n}}};
    const std::string file = fmt::format("vtk/fluid_{:06d}.vtp", frame);
    io::write_vtp(out.file(file), points, scalars, vectors);
    return {{"fluid", file}, write_dem_frame(out, frame, *dem_)};
  }

  bool done() const override { return analysis_ && analysis_->done(); }

  void observe(io::OutputDir& out) override {
    if (analysis_) analysis_->observe(*this, out);
    if (reference_ && time_ > settings_.release_time) reference_.reset();  // no longer needed
  }

  void save(io::CheckpointWriter& out) const override {
    out.tag("sph-dem");
    out.value(time_), out.value(steps_), out.value(last_dt_), out.value(substeps_);
    save_fluid_state(out, *solver_);
    save_dem_state(out, *dem_);
    out.tag("coupling");
    out.array(coupling_->fluid_fraction());
    out.array(coupling_->pairs().fluid_reference());
    out.array(coupling_->pairs().solid_reference());
    out.array(by_id_eps_), out.array(by_id_drag_);
    out.value<std::uint8_t>(reference_ ? 1 : 0);
    if (reference_) {
      out.value(reference_time_);
      save_fluid_state(out, *reference_);
    }
    out.tag("coupled-analysis");
    if (analysis_) analysis_->save(out);
    out.tag("end");
  }

  void load(io::CheckpointReader& in) override {
    in.tag("sph-dem");
    time_ = in.value<double>(), steps_ = in.value<std::uint64_t>(), last_dt_ = in.value<double>();
    substeps_ = in.value<std::uint64_t>();
    load_fluid_state(in, *solver_);
    load_dem_state(in, *dem_);
    in.tag("coupling");
    auto eps = in.array<double>();
    const auto fluid_reference = in.array<Vec3>();
    const auto solid_reference = in.array<Vec3>();
    coupling_->restore(std::move(eps), fluid_reference, solid_reference);
    by_id_eps_ = in.array<double>(), by_id_drag_ = in.array<Vec3>();
    if (in.value<std::uint8_t>()) {
      reference_time_ = in.value<double>();
      if (reference_) load_fluid_state(in, *reference_);
    } else {
      reference_.reset();
    }
    in.tag("coupled-analysis");
    if (analysis_) analysis_->load(in);
  }

  void finish(io::OutputDir& out, nlohmann::json& results) override {
    results["fluid_particles"] = solver_->particles().owned();
    results["solid_particles"] = dem_->particles().owned();
    results["coupling_mode"] = coupling::to_string(settings_.mode);
    results["drag_law"] = coupling_->drag().name();
    results["kernel"] = sph::kernel_name(case_.kernel);
    results["coupling_kernel"] = settings_.kernel.empty() ? sph::kernel_name(case_.kernel) : settings_.kernel;
    results["dem_substeps"] = substeps_;
    results["fluid_solid_pair_builds"] = coupling_->pairs().builds();
    if (analysis_) analysis_->finish(*this, out, results);
  }

 private:
  // CoupledProbe.
  double release_time() const override { return settings_.release_time; }
  double fluid_gravity_time() const override { return settings_.fluid_gravity_time; }
  const dem::DemSolver& solids() const override { return *dem_; }
  double solid_fluid_fraction(std::int64_t id) const override { return by_id_eps_[id]; }
  Vec3 solid_drag(std::int64_t id) const override { return by_id_drag_[id]; }
  Vec3 mean_fluid_velocity(int axis, double level, double thickness) const override {
    return slab_mean_velocity(solver_->particles(), domain_, axis, level, thickness);
  }
  double mean_pressure(int axis, double level, double thickness) const override {
    return slab_mean_pressure(solver_->particles(), domain_, axis, level, thickness);
  }
  double reference_mean_pressure(int axis, double level, double thickness) const override {
    return reference_ ? slab_mean_pressure(reference_->particles(), domain_, axis, level, thickness) : NAN;
  }
  double reference_fluid_volume() const override { return reference_ ? fluid_volume_of(reference_->particles()) : NAN; }
  double fluid_mass() const override {
    double m = 0.0;
    for (std::size_t a = 0; a < solver_->particles().owned(); ++a) m += solver_->particles().mass[a];
    return m;
  }
  double fluid_volume() const override { return fluid_volume_of(solver_->particles()); }
  const coupling::DragLaw& drag() const override { return coupling_->drag(); }
  FluidProperties fluid() const override {
    return {case_.reference_density, case_.dynamic_viscosity, norm(fluid_gravity_)};
  }
  Vec3 gravity() const override { return fluid_gravity_; }
  const Domain& domain() const override { return domain_; }

  void apply_fluid_fraction() {
    if (settings_.mode != coupling::CouplingMode::two_way) return;
    auto& fluid = solver_->particles_for_coupling();
    const auto& eps = coupling_->fluid_fraction();
    std::copy(eps.begin(), eps.end(), fluid.fluid_fraction.begin());
  }

  void record_samples() {
    const auto& p = dem_->particles();
    const auto& samples = coupling_->samples();
    const auto& interactions = coupling_->interactions();
    for (std::size_t i = 0; i < p.owned(); ++i) {
      by_id_eps_[p.id[i]] = samples[i].fluid_fraction;
      by_id_drag_[p.id[i]] = interactions[i].drag;
    }
  }

  // The fluid-only companion follows the main run until release.
  void advance_reference(bool settling) {
    if (!reference_ || reference_time_ > settings_.release_time) return;
    while (reference_time_ < time_ - 1e-12 * std::max(1.0, time_)) {
      const double dt = std::min(reference_->stable_time_step(), time_ - reference_time_);
      reference_->advance(dt);
      if (settling && damping_rate_ > 0.0) reference_->scale_velocities(1.0 / (1.0 + damping_rate_ * dt));
      reference_time_ = (time_ - reference_time_ - dt) < 1e-12 ? time_ : reference_time_ + dt;
      reference_->check(reference_time_);
    }
  }

  Domain domain_;
  SphCase case_;
  coupling::CouplingSettings settings_;
  double end_time_, settling_duration_, damping_rate_;
  Vec3 fluid_gravity_;
  bool movable_solids_ = false;
  std::unique_ptr<dem::DemSolver> dem_;
  std::unique_ptr<sph::WcsphSolver> solver_;
  std::unique_ptr<coupling::SphSolidCoupling> coupling_;
  std::unique_ptr<CoupledAnalysis> analysis_;
  std::unique_ptr<sph::WcsphSolver> reference_;
  double reference_time_ = 0.0;
  StopTimes stops_;
  std::vector<double> by_id_eps_;
  std::vector<Vec3> by_id_drag_;
  double time_ = 0.0, last_dt_ = 0.0;
  std::uint64_t steps_ = 0, substeps_ = 0;
};

}  // namespace

std::unique_ptr<Simulation> make_sph_dem_simulation(const Config& config, const Domain& domain, io::OutputDir&) {
  return std::make_unique<SphDemSimulation>(config, domain);
}

}  // namespace laden::run
