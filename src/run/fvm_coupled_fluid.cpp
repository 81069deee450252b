#include "fvm_coupled_fluid.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "coupling_settings.hpp"
#include "csv_writer.hpp"
#include "fvm_checkpoint.hpp"
#include "fvm_dem_case_records.hpp"
#include "fvm_dem_slab.hpp"
#include "fvm_fluid_fields.hpp"
#include "fvm_setup.hpp"
#include "fvm_solid_coupling.hpp"
#include "vtk_writer.hpp"

namespace laden::run {

namespace {

class FvmCoupledFluid final : public CoupledFluid {
 public:
  FvmCoupledFluid(const Config& config, const Domain& domain, const dem::ParticleStore& solids,
                  const FvmCoupledOptions& options)
      : solids_(solids),
        fluid_(fvm_grid_from_config(config, domain), fvm_settings_from_config(config)),
        settings_(coupling::coupling_settings_from_config(config, 1.0)),
        fixed_dt_(config.real("fvm.fixed_dt")),
        fluid_gravity_(config.vec3("fluid.gravity")),
        movable_(options.movable_solids),
        records_(options.records),
        vtk_format_(io::vtk_format_named(config.string("case.vtk_format"))) {
    apply_fvm_initial_conditions(config, fluid_);
    if (config.boolean("fvm.porous_zone.enabled"))
      config.fail("fvm.porous_zone.enabled", "false in a case with solids (the solids make the porosity)");
    if (movable_ && settings_.fluid_gravity_time > settings_.release_time)
      config.fail("coupling.fluid_gravity_time",
                  "at most coupling.release_time for fluid.method = \"fvm\" (the fluid rests without body force "
                  "only while the solids are held)");
    coupling_ = std::make_unique<coupling::FvmSolidCoupling>(
        fluid_.grid(), fvm_porosity_mapping_from_config(config, fluid_.grid()), fvm_velocity_sampling(config),
        coupling::make_drag_law_registry().make(config.string("coupling.drag"), config), fluid_.settings().density,
        fluid_.settings().viscosity);
    coupling_->set_drag_share_source(fluid_.settings().drag_share_source);
    coupling_->update_fluid_fraction(solids);
    if (two_way()) fluid_.initialise_fluid_fraction(coupling_->fluid_fraction());
    coupling_->sample(fluid_, solids, Vec3{});  // eps_i for the first series row
    axis_ = gravity_axis(fluid_gravity_);
    down_ = fluid_gravity_[axis_] < 0 ? -1.0 : 1.0;
  }

  FluidProperties properties() const override {
    return {fluid_.settings().density, fluid_.settings().viscosity, norm(fluid_gravity_)};
  }
  const coupling::DragLaw& drag() const override { return coupling_->drag(); }

  double stable_time_step(double t) const override {
    // A fluid at rest without body force, around held solids, stays at rest: only the clock moves.
    const double stable = fixed_dt_ > 0.0 ? fixed_dt_ : fluid_.stable_time_step();
    return active(t) ? stable : std::max(stable, 1e-3);
  }

  void sample(const dem::ParticleStore& solids, const Vec3& gravity_now) override {
    coupling_->sample(fluid_, solids, gravity_now);
  }
  const std::vector<coupling::SolidInteraction>& interactions() const override { return coupling_->interactions(); }
  double sampled_fluid_fraction(std::size_t i) const override { return coupling_->samples()[i].fluid_fraction; }

  // The cell source is made from the last sample when the fluid steps.
  void replace_drag(std::span<const Vec3> drag) override { coupling_->replace_drag(drag); }
  void use_pressure_gradient(std::span<const Vec3> gradient, const dem::ParticleStore& solids) override {
    coupling_->use_pressure_gradient(gradient, solids);
  }
  void add_forces(std::span<const Vec3> on_solid, std::span<const Vec3> unscaled) override {
    coupling_->add_forces(on_solid, unscaled);
  }
  void take_interaction_forces(double) override {}

  void solids_moved(const dem::ParticleStore& solids, bool moved) override {
    solids_moved_ = moved;
    if (moved) coupling_->update_fluid_fraction(solids);  // eps^{n+1} where the solids are now
  }

  void advance(double t_start, double t_end) override {
    if (!active(t_start)) return;
    if (two_way()) {
      if (solids_moved_) fluid_.set_fluid_fraction(coupling_->fluid_fraction());
      coupling_->momentum_source(source_explicit_, source_implicit_);
      fluid_.set_momentum_source(source_explicit_, source_implicit_);
    }
    fluid_.advance(t_end - t_start);
    // Relative to the fluxes: meaningful while the solids move (a fluid at rest gives 0 / 0).
    if (solids_moved_ || !movable_) max_continuity_ = std::max(max_continuity_, fluid_.continuity_residual());
    pressure_iterations_ += fluid_.last_step().pressure.iterations;
    ++fluid_steps_;
  }

  void observe(const CoupledProbe& probe, double t) override {
    if (t <= settings_.release_time) return;
    if (records_ == FvmCaseRecords::sphere_in_one_cell) in_cell_.observe(probe, fluid_.grid(), axis_, down_);
    if (records_ == FvmCaseRecords::block_layers) {
      layers_.observe(probe, axis_);
      block_velocity_.observe(probe, axis_, down_);
    }
  }

  std::unique_ptr<FluidFields> fields() const override { return std::make_unique<FvmFluidFields>(fluid_); }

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

  std::optional<UnconvergedSolves> unconverged_solves() const override { return fluid_.unconverged_solves(); }

  std::vector<std::string> series_columns() const override { return {"continuity_residual"}; }
  std::vector<double> series_values() const override { return {fluid_.continuity_residual()}; }

  FrameFile write_frame(io::OutputDir& out, int frame) override {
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
                  scalars, vectors, vtk_format_);
    return {"fluid", file};
  }

  std::string checkpoint_name() const override { return "fvm-dem"; }
  void save_fluid(io::CheckpointWriter& out) const override {
    out.value(fluid_steps_), out.value(max_continuity_), out.value(pressure_iterations_);
    save_fvm_state(out, fluid_);
  }
  void load_fluid(io::CheckpointReader& in) override {
    fluid_steps_ = in.value<std::uint64_t>();
    max_continuity_ = in.value<double>(), pressure_iterations_ = in.value<std::uint64_t>();
    load_fvm_state(in, fluid_);
  }
  void save_coupling(io::CheckpointWriter& out) const override { out.array(coupling_->fluid_fraction()); }
  void load_coupling(io::CheckpointReader& in) override { coupling_->restore_fluid_fraction(in.array<double>()); }
  void save_records(io::CheckpointWriter& out) const override {
    in_cell_.save(out);
    layers_.save(out);
    block_velocity_.save(out);
  }
  void load_records(io::CheckpointReader& in) override {
    in_cell_.load(in);
    layers_.load(in);
    block_velocity_.load(in);
  }

  void finish(io::OutputDir&, nlohmann::json& results) override {
    const fvm::Grid& grid = fluid_.grid();
    results["cells"] = {grid.n(0), grid.n(1), grid.n(2)};
    results["cell_size"] = {grid.h(0), grid.h(1), grid.h(2)};
    results["cell_faces"] = {{"x", grid.face_coordinates(0)}, {"y", grid.face_coordinates(1)},
                             {"z", grid.face_coordinates(2)}};
    results["subcells"] = coupling_->transfer_grid().subcells_per_axis();
    results["porosity_mapping"] = coupling_->mapping() == coupling::PorosityMapping::smoothed ? "smoothed" : "transfer_grid";
    results["total_solid_volume_mapped"] = coupling_->total_solid_volume();
    double spheres = 0.0;
    for (std::size_t i = 0; i < solids_.owned(); ++i) spheres += std::pow(solids_.radius[i], 3);
    results["total_solid_volume_spheres"] = 4.0 / 3.0 * std::numbers::pi * spheres;
    results["fluid_steps"] = fluid_steps_;
    results["max_continuity_residual"] = max_continuity_;
    results["mean_pressure_iterations"] = fluid_steps_ ? double(pressure_iterations_) / double(fluid_steps_) : 0.0;
  }

  void finish_records(const CoupledProbe& probe, io::OutputDir& out, nlohmann::json& results) override {
    if (records_ == FvmCaseRecords::sphere_in_one_cell) {
      in_cell_.finish(probe, results);
      io::write_csv(out.file("profiles/cell_faces.csv"), {"z_face"}, {fluid_.grid().face_coordinates(axis_)});
    }
    if (records_ == FvmCaseRecords::block_layers) {
      layers_.finish(out, results, down_);
      block_velocity_.finish(results);
    }
  }

 private:
  bool two_way() const { return settings_.mode == coupling::CouplingMode::two_way; }
  bool active(double t) const { return t >= settings_.fluid_gravity_time; }
  double container_volume() const {
    const fvm::Grid& grid = fluid_.grid();
    return grid.cell_volume() * double(grid.cell_count());
  }

  const dem::ParticleStore& solids_;
  fvm::FvmSolver fluid_;
  coupling::CouplingSettings settings_;
  double fixed_dt_;
  Vec3 fluid_gravity_;
  bool movable_;
  FvmCaseRecords records_;
  io::VtkFormat vtk_format_;
  int axis_ = 2;
  double down_ = -1.0;
  bool solids_moved_ = false;
  std::unique_ptr<coupling::FvmSolidCoupling> coupling_;
  SphereInOneCellRecord in_cell_;
  LayerFractionRecord layers_;
  BlockVelocityRecord block_velocity_;
  std::vector<Vec3> source_explicit_;
  std::vector<double> source_implicit_;
  double max_continuity_ = 0.0;
  std::uint64_t fluid_steps_ = 0, pressure_iterations_ = 0;
};

}  // namespace

std::unique_ptr<CoupledFluid> make_fvm_coupled_fluid(const Config& config, const Domain& domain,
                                                     const dem::ParticleStore& solids,
                                                     const FvmCoupledOptions& options) {
  return std::make_unique<FvmCoupledFluid>(config, domain, solids, options);
}

}  // namespace laden::run
