// coupling.analysis.kind = "porous_block_flow" (the paper, section "Flow
// through a porous block"): fluid driven by gravity through a block of fixed
// spheres in a container periodic along gravity. series.csv: t,u_plane, the
// volume-weighted mean fluid velocity along gravity on the slab at
// coupling.analysis.plane. The steady window is the last steady_fraction of
// the time after the fluid gravity starts. summary.json: steady_velocity,
// layer_fluid_fractions (mean eps_i per layer over the window) and the
// analytic velocities of the total force balance (sph_dem_analytic.hpp) with
// eps of the block's lattice everywhere (analytic_velocity_uniform) and with
// the measured layer values (analytic_velocity_measured).
#include <cmath>
#include <numbers>

#include "sph_dem_analysis.hpp"
#include "sph_dem_fill.hpp"

namespace laden::run {

namespace {

class BlockFlowAnalysis final : public CoupledAnalysis {
 public:
  BlockFlowAnalysis(const Config& config, const Domain&)
      : steady_fraction_(config.real("coupling.analysis.steady_fraction")),
        plane_(config.real("coupling.analysis.plane")),
        slab_(config.real("coupling.analysis.slab")) {
    const auto blocks = config.tables("solids.blocks");
    if (blocks.size() != 1) config.fail("solids.blocks", "one block of spheres for the porous_block_flow analysis");
    lattice_fraction_ = block_region_fluid_fraction(blocks[0], config.real("solids.diameter"));
    axis_ = gravity_axis(config.vec3("fluid.gravity"));
    down_ = config.vec3("fluid.gravity")[axis_] < 0 ? -1.0 : 1.0;
    const double flow_start = config.real("coupling.fluid_gravity_time");
    window_start_ = config.real("case.end_time") - steady_fraction_ * (config.real("case.end_time") - flow_start);
  }

  std::vector<std::string> series_columns() const override { return {"u_plane"}; }
  std::vector<double> series_values(const CoupledProbe& probe) const override { return {plane_velocity(probe)}; }

  void observe(const CoupledProbe& probe, io::OutputDir&) override {
    if (probe.time() < window_start_) return;
    const auto& p = probe.solids().particles();
    if (layers_.level.empty()) {
      layers_ = sphere_layers(p, axis_);
      if (layer_sum_.size() != layers_.level.size()) layer_sum_.assign(layers_.level.size(), 0.0);
    }
    for (std::size_t l = 0; l < layers_.level.size(); ++l) {
      double sum = 0.0;
      for (auto id : layers_.ids[l]) sum += probe.solid_fluid_fraction(id);
      layer_sum_[l] += sum / static_cast<double>(layers_.ids[l].size());
    }
    velocity_sum_ += plane_velocity(probe);
    ++samples_;
  }

  void finish(const CoupledProbe& probe, io::OutputDir&, nlohmann::json& results) override {
    const auto& p = probe.solids().particles();
    const double d = 2.0 * p.radius[0];
    double solid_volume = 0.0;
    for (std::size_t i = 0; i < p.owned(); ++i) solid_volume += p.volume[i];
    const FluidProperties fluid = probe.fluid();
    const double driving = (probe.fluid_mass() + fluid.density * solid_volume) * fluid.gravity;
    std::vector<SphereLayer> uniform{{static_cast<double>(p.owned()), lattice_fraction_}};
    std::vector<SphereLayer> measured;
    std::vector<double> layer_eps;
    for (std::size_t l = 0; l < layers_.level.size(); ++l) {
      layer_eps.push_back(layer_sum_[l] / samples_);
      measured.push_back({static_cast<double>(layers_.ids[l].size()), layer_eps.back()});
    }
    results["steady_velocity"] = samples_ > 0 ? velocity_sum_ / samples_ : NAN;
    results["layer_fluid_fractions"] = layer_eps;
    results["lattice_fluid_fraction"] = lattice_fraction_;
    results["analytic_velocity_uniform"] = analytic_block_flow_velocity(probe.drag(), d, uniform, driving, fluid);
    results["analytic_velocity_measured"] =
        measured.empty() ? NAN : analytic_block_flow_velocity(probe.drag(), d, measured, driving, fluid);
    results["fluid_mass"] = probe.fluid_mass();
    results["driving_force"] = driving;
    results["window_start"] = window_start_;
    results["window_samples"] = samples_;
  }

  void save(io::CheckpointWriter& out) const override {
    out.value(velocity_sum_), out.value(samples_), out.array(layer_sum_);
  }
  void load(io::CheckpointReader& in) override {
    velocity_sum_ = in.value<double>(), samples_ = in.value<std::uint64_t>(), layer_sum_ = in.array<double>();
  }

 private:
  double plane_velocity(const CoupledProbe& probe) const {
    return down_ * probe.mean_fluid_velocity(axis_, plane_, slab_)[axis_];
  }

  double steady_fraction_, plane_, slab_;
  double lattice_fraction_ = 1.0;
  int axis_ = 2;
  double down_ = -1.0;
  double window_start_ = 0.0;
  SphereLayers layers_;
  std::vector<double> layer_sum_;
  double velocity_sum_ = 0.0;
  std::uint64_t samples_ = 0;
};

}  // namespace

std::unique_ptr<CoupledAnalysis> make_porous_block_flow_analysis(const Config& config, const Domain& domain) {
  return std::make_unique<BlockFlowAnalysis>(config, domain);
}

}  // namespace laden::run
