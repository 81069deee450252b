#include "stop_times.hpp"
#include "fvm_dem_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include <fmt/format.h>

#include "coupling_keys.hpp"
#include "csv_writer.hpp"
#include "dem_setup.hpp"
#include "dem_simulation.hpp"
#include "errors.hpp"
#include "fvm_checkpoint.hpp"
#include "fvm_dem_case_records.hpp"
#include "fvm_dem_slab.hpp"
#include "fvm_setup.hpp"
#include "fvm_solid_coupling.hpp"
#include "sph_dem_analysis.hpp"
#include "vtk_writer.hpp"

namespace laden::run {

namespace {

class FvmDemSimulation final : public Simulation, private CoupledProbe {
 public:
  FvmDemSimulation(const Config& config, const Domain& domain)
      : domain_(domain),
        fluid_(fvm_grid_from_config(config, domain), fvm_settings_from_config(config)),
        settings_(coupling::coupling_settings_from_config(config, 1.0)),
        end_time_(config.real("case.end_time")),
        fixed_dt_(config.real("fvm.fixed_dt")),
        fluid_gravity_(config.vec3("fluid.gravity")),
        kind_(config.string("coupling.analysis.kind")) {
    apply_fvm_initial_conditions(config, fluid_);
    if (config.boolean("fvm.porous_zone.enabled"))
      config.fail("fvm.porous_zone.enabled", "false in a case with solids (the solids make the porosity)");

    dem::DemSetup setup = dem::setup_from_config(config, domain);
    setup.settings.ambient_density = fluid_.settings().density;  // eq:f_g_damping with rho_f
    for (std::size_t i = 0; i < setup.particles.owned(); ++i) movable_ = movable_ || !setup.particles.fixed[i];
    if (movable_ && norm(setup.settings.gravity - fluid_gravity_) > 1e-12 * norm(fluid_gravity_))
      config.fail("solids.gravity", "equal to fluid.gravity in a coupled case with moving solids");
    if (movable_ && settings_.fluid_gravity_time > settings_.release_time)
      config.fail("coupling.fluid_gravity_time",
                  "at most coupling.release_time for fluid.method = \"fvm\" (the fluid rests without body force "
                  "only while the solids are held)");
    dem_ = std::make_unique<dem::DemSolver>(domain, std::move(setup.model), setup.settings, std::move(setup.particles));

    coupling_ = std::make_unique<coupling::FvmSolidCoupling>(
        fluid_.grid(), fvm_porosity_mapping_from_config(config, fluid_.grid()), fvm_velocity_sampling(config),
        coupling::make_drag_law_registry().make(config.string("coupling.drag"), config), fluid_.settings().density,
        fluid_.settings().viscosity);
    coupling_->update_fluid_fraction(dem_->particles());
    if (two_way()) fluid_.initialise_fluid_fraction(coupling_->fluid_fraction());
    by_id_eps_.assign(dem_->particles().owned(), 1.0);
    by_id_drag_.assign(dem_->particles().owned(), Vec3{});
    record_samples_now();

    analysis_ = make_coupled_analysis(config, domain);
    axis_ = gravity_axis(fluid_gravity_);
    down_ = fluid_gravity_[axis_] < 0 ? -1.0 : 1.0;
    for (double t : {settings_.release_time, settings_.fluid_gravity_time})
      if (t > 0.0) stops_.add(t);
  }

  double time() const override { return time_; }
  double end_time() const override { return end_time_; }
  std::uint64_t step_count() const override { return steps_; }
  void schedule_stop(double t) override { stops_.add(t); }

  void advance() override {
    const bool fluid_active = time_ >= settings_.fluid_gravity_time;
    // A fluid at rest without body force, around held solids, stays at rest: only the clock moves.
    double stable = fixed_dt_ > 0.0 ? fixed_dt_ : fluid_.stable_time_step();
    if (!fluid_active) stable = std::max(stable, 1e-3);
    const double target = stops_.step_end(time_, stable, end_time_);
    const double dt = target - time_;
    const bool released = time_ >= settings_.release_time;
    const Vec3 g_now = fluid_active ? fluid_gravity_ : Vec3{};

    // 1. Fluid at the solids (eps^n, u^n), F_D and F_int.
    coupling_->sample(fluid_, dem_->particles(), g_now);
    record_samples();
    // 2. DEM sub-steps with F_int (eq:sp_newton); held solids do not move.
    const bool solids_move = released && movable_;
    if (solids_move) {
      auto& solids = dem_->particles();
      const auto& interaction = coupling_->interactions();
      for (std::size_t i = 0; i < solids.owned(); ++i) solids.external_force[i] = interaction[i].interaction;
      solids.external_force_active = true;
      substeps_ += dem_->advance(dt);
      // 3. eps^{n+1} where the solids are now.
      coupling_->update_fluid_fraction(dem_->particles());
    }
    // 4-5. Two-way feedback, then the fluid step.
    if (fluid_active) {
      if (two_way()) {
        if (solids_move) fluid_.set_fluid_fraction(coupling_->fluid_fraction());
        coupling_->momentum_source(source_explicit_, source_implicit_);
        fluid_.set_momentum_source(source_explicit_, source_implicit_);
      }
      fluid_.advance(dt);
      // Relative to the fluxes: meaningful while the solids move (a fluid at rest gives 0 / 0).
      if (solids_move || !movable_) max_continuity_ = std::max(max_continuity_, fluid_.continuity_residual());
      pressure_iterations_ += fluid_.last_step().pressure.iterations;
      ++fluid_steps_;
    }
    time_ = target;
    ++steps_;
    last_dt_ = dt;
  }

  std::vector<std::string> series_columns() const override {
    if (analysis_) return analysis_->series_columns();
    return {"dt", "solid_velocity_x", "solid_velocity_y", "solid_velocity_z", "mean_solid_fluid_fraction",
            "continuity_residual"};
  }

  std::vector<double> series_values() const override {
    if (analysis_) return analysis_->series_values(*this);
    const auto& p = dem_->particles();
    Vec3 v;
    double eps = 0.0;
    for (std::size_t i = 0; i < p.owned(); ++i) v += p.velocity[i], eps += by_id_eps_[p.id[i]];
    const double n = std::max<double>(1.0, p.owned());
    return {last_dt_, v.x / n, v.y / n, v.z / n, eps / n, fluid_.continuity_residual()};
  }

  std::vector<FrameFile> write_frame(io::OutputDir& out, int frame) override {
    const fvm::Grid& grid = fluid_.grid();
    std::vector<io::ScalarField> scalars{{"pressure", {}}, {"eps", {}}, {"eps_solids", {}}};
    std::vector<io::VectorField> vectors{{"velocity", {}}};
    const auto& eps_solids = coupling_->fluid_fraction();
    for (int k = 0; k < grid.n(2); ++k)
      for (int j = 0; j < grid.n(1); ++j)
        for (int i = 0; i < grid.n(0); ++i) {
          scalars[0].values.push_back(fluid_.pressure(i, j, k));
          scalars[1].values.push_back(fluid_.fluid_fraction(i, j, k));
          scalars[2].values.push_back(eps_solids[grid.cell_id(i, j, k)]);
          vectors[0].values.push_back(fluid_.cell_velocity(i, j, k));
        }
    const std::string file = fmt::format("vtk/fluid_{:06d}.vtr", frame);
    io::write_vtr(out.file(file), grid.face_coordinates(0), grid.face_coordinates(1), grid.face_coordinates(2),
                  scalars, vectors);
    return {{"fluid", file}, write_dem_frame(out, frame, *dem_)};
  }

  bool done() const override { return analysis_ && analysis_->done(); }

  void observe(io::OutputDir& out) override {
    if (analysis_) analysis_->observe(*this, out);
    if (time_ <= settings_.release_time) return;
    if (kind_ == "single_particle") in_cell_.observe(*this, fluid_.grid(), axis_, down_);
    if (kind_ == "porous_block_settling") {
      layers_.observe(*this, axis_);
      block_velocity_.observe(*this, axis_, down_);
    }
  }

  void save(io::CheckpointWriter& out) const override {
    out.tag("fvm-dem");
    out.value(time_), out.value(steps_), out.value(last_dt_), out.value(substeps_), out.value(fluid_steps_);
    out.value(max_continuity_), out.value(pressure_iterations_);
    save_fvm_state(out, fluid_);
    save_dem_state(out, *dem_);
    out.tag("coupling");
    out.array(coupling_->fluid_fraction());
    out.array(by_id_eps_), out.array(by_id_drag_);
    out.tag("coupled-analysis");
    if (analysis_) analysis_->save(out);
    in_cell_.save(out);
    layers_.save(out);
    block_velocity_.save(out);
    out.tag("end");
  }

  void load(io::CheckpointReader& in) override {
    in.tag("fvm-dem");
    time_ = in.value<double>(), steps_ = in.value<std::uint64_t>(), last_dt_ = in.value<double>();
    substeps_ = in.value<std::uint64_t>(), fluid_steps_ = in.value<std::uint64_t>();
    max_continuity_ = in.value<double>(), pressure_iterations_ = in.value<std::uint64_t>();
    load_fvm_state(in, fluid_);
    load_dem_state(in, *dem_);
    in.tag("coupling");
    coupling_->restore_fluid_fraction(in.array<double>());
    by_id_eps_ = in.array<double>(), by_id_drag_ = in.array<Vec3>();
    in.tag("coupled-analysis");
    if (analysis_) analysis_->load(in);
    in_cell_.load(in);
    layers_.load(in);
    block_velocity_.load(in);
  }

  void finish(io::OutputDir& out, nlohmann::json& results) override {
    const fvm::Grid& grid = fluid_.grid();
    results["cells"] = {grid.n(0), grid.n(1), grid.n(2)};
    results["cell_size"] = {grid.h(0), grid.h(1), grid.h(2)};
    results["cell_faces"] = {{"x", grid.face_coordinates(0)}, {"y", grid.face_coordinates(1)},
                             {"z", grid.face_coordinates(2)}};
    results["subcells"] = coupling_->transfer_grid().subcells_per_axis();
    results["porosity_mapping"] = coupling_->mapping() == coupling::PorosityMapping::smoothed ? "smoothed" : "transfer_grid";
    results["total_solid_volume_mapped"] = coupling_->total_solid_volume();
    double spheres = 0.0;
    for (std::size_t i = 0; i < dem_->particles().owned(); ++i) spheres += std::pow(dem_->particles().radius[i], 3);
    results["total_solid_volume_spheres"] = 4.0 / 3.0 * std::numbers::pi * spheres;
    results["solid_particles"] = dem_->particles().owned();
    results["coupling_mode"] = coupling::to_string(settings_.mode);
    results["drag_law"] = coupling_->drag().name();
    results["dem_substeps"] = substeps_;
    results["fluid_steps"] = fluid_steps_;
    results["max_continuity_residual"] = max_continuity_;
    results["mean_pressure_iterations"] = fluid_steps_ ? double(pressure_iterations_) / double(fluid_steps_) : 0.0;
    if (analysis_) analysis_->finish(*this, out, results);
    if (kind_ == "single_particle") {
      in_cell_.finish(*this, results);
      io::write_csv(out.file("profiles/cell_faces.csv"), {"z_face"}, {grid.face_coordinates(axis_)});
    }
    if (kind_ == "porous_block_settling") {
      layers_.finish(out, results, down_);
      block_velocity_.finish(results);
    }
  }

 private:
  bool two_way() const { return settings_.mode == coupling::CouplingMode::two_way; }

  // CoupledProbe.
  double release_time() const override { return settings_.release_time; }
  double fluid_gravity_time() const override { return settings_.fluid_gravity_time; }
  const dem::DemSolver& solids() const override { return *dem_; }
  double solid_fluid_fraction(std::int64_t id) const override { return by_id_eps_[id]; }
  Vec3 solid_drag(std::int64_t id) const override { return by_id_drag_[id]; }
  Vec3 mean_fluid_velocity(int axis, double level, double thickness) const override {
    return fvm_slab_mean_velocity(fluid_, axis, level, thickness);
  }
  double mean_pressure(int axis, double level, double) const override {
    return fvm_plane_mean_pressure(fluid_, axis, level);
  }
  // The fluid-only companion of an incompressible fluid filling the grid up
  // to its open face is the hydrostatic state the solver starts from (and
  // keeps, exactly, without solids): rho_f g . (x - x_open).
  double reference_mean_pressure(int axis, double level, double) const override {
    const fvm::Grid& grid = fluid_.grid();
    for (int side = 1; side >= 0; --side)
      if (grid.face(axis, side).kind == fvm::FaceKind::open) {
        const double x_open = side ? grid.hi()[axis] : grid.lo()[axis];
        return grid.face(axis, side).pressure + fluid_.settings().density * fluid_gravity_[axis] * (level - x_open);
      }
    return NAN;
  }
  double reference_fluid_volume() const override { return container_volume(); }
  double fluid_mass() const override {
    const fvm::Grid& grid = fluid_.grid();
    double sum = 0.0;
    for (int k = 0; k < grid.n(2); ++k)
      for (int j = 0; j < grid.n(1); ++j)
        for (int i = 0; i < grid.n(0); ++i) sum += fluid_.fluid_fraction(i, j, k);
    return fluid_.settings().density * sum * grid.cell_volume();
  }
  double fluid_volume() const override { return container_volume(); }
  const coupling::DragLaw& drag() const override { return coupling_->drag(); }
  FluidProperties fluid() const override {
    return {fluid_.settings().density, fluid_.settings().viscosity, norm(fluid_gravity_)};
  }
  Vec3 gravity() const override { return fluid_gravity_; }
  const Domain& domain() const override { return domain_; }

  double container_volume() const {
    const fvm::Grid& grid = fluid_.grid();
    return grid.cell_volume() * double(grid.cell_count());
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
  void record_samples_now() {
    coupling_->sample(fluid_, dem_->particles(), Vec3{});
    record_samples();
  }

  Domain domain_;
  fvm::FvmSolver fluid_;
  coupling::CouplingSettings settings_;
  double end_time_, fixed_dt_;
  Vec3 fluid_gravity_;
  std::string kind_;
  bool movable_ = false;
  int axis_ = 2;
  double down_ = -1.0;
  std::unique_ptr<dem::DemSolver> dem_;
  std::unique_ptr<coupling::FvmSolidCoupling> coupling_;
  std::unique_ptr<CoupledAnalysis> analysis_;
  SphereInOneCellRecord in_cell_;
  LayerFractionRecord layers_;
  BlockVelocityRecord block_velocity_;
  StopTimes stops_;
  std::vector<double> by_id_eps_;
  std::vector<Vec3> by_id_drag_;
  std::vector<Vec3> source_explicit_;
  std::vector<double> source_implicit_;
  double time_ = 0.0, last_dt_ = 0.0, max_continuity_ = 0.0;
  std::uint64_t steps_ = 0, substeps_ = 0, fluid_steps_ = 0, pressure_iterations_ = 0;
};

}  // namespace

std::unique_ptr<Simulation> make_fvm_dem_simulation(const Config& config, const Domain& domain, io::OutputDir&) {
  return std::make_unique<FvmDemSimulation>(config, domain);
}

}  // namespace laden::run
