// coupling.analysis.kind = "single_particle" (the paper, section "Solid
// particle sedimentation test"): one sphere released in still fluid.
// series.csv: t,z,v_z,eps of the sphere (id 0) after release. The averaging
// window is the last steady_fraction of the fall between release and the
// moment the sphere's lowest point comes within bottom_clearance of the
// bottom wall (or the end of the run). summary.json: terminal_velocity (mean
// |v| along gravity over the window), fluid_fraction_at_particle (mean eps
// over the window) and analytic_terminal_velocity (eq:vel_terminal_calc with
// the drag as applied, at that eps, u_f = 0).
#include <cmath>
#include <limits>

#include "sph_dem_analysis.hpp"

namespace laden::run {

namespace {

class SingleParticleAnalysis final : public CoupledAnalysis {
 public:
  SingleParticleAnalysis(const Config& config, const Domain& domain)
      : steady_fraction_(config.real("coupling.analysis.steady_fraction")),
        clearance_(config.real("coupling.analysis.bottom_clearance")),
        end_at_clearance_(config.boolean("coupling.analysis.end_at_clearance")) {
    const int n = static_cast<int>(config.tables("solids.spheres").size() + config.tables("solids.blocks").size());
    if (n != 1 || !config.tables("solids.blocks").empty())
      config.fail("solids.spheres", "exactly one [[solids.spheres]] entry for the single_particle analysis");
    axis_ = gravity_axis(config.vec3("solids.gravity"));
    down_ = config.vec3("solids.gravity")[axis_] < 0 ? -1.0 : 1.0;
    bottom_ = down_ < 0 ? domain.lo[axis_] : domain.hi[axis_];
  }

  std::vector<std::string> series_columns() const override { return {"z", "v_z", "eps"}; }

  std::vector<double> series_values(const CoupledProbe& probe) const override {
    const auto& p = probe.solids().particles();
    return {p.position[0][axis_], p.velocity[0][axis_], probe.solid_fluid_fraction(p.id[0])};
  }

  void observe(const CoupledProbe& probe, io::OutputDir&) override {
    if (probe.time() <= probe.release_time()) return;
    const auto& p = probe.solids().particles();
    const double height = down_ * (bottom_ - p.position[0][axis_]) - p.radius[0];  // lowest point above the bottom
    time_.push_back(probe.time());
    speed_.push_back(down_ * p.velocity[0][axis_]);
    eps_.push_back(probe.solid_fluid_fraction(p.id[0]));
    height_.push_back(height);
  }

  void finish(const CoupledProbe& probe, io::OutputDir&, nlohmann::json& results) override {
    const auto& p = probe.solids().particles();
    std::size_t end = time_.size();
    for (std::size_t k = 0; k < time_.size(); ++k)
      if (height_[k] < clearance_) {
        end = k;
        break;
      }
    const double t0 = probe.release_time();
    const double t_end = end > 0 ? time_[end - 1] : t0;
    const double t_start = t_end - steady_fraction_ * (t_end - t0);
    std::size_t begin = 0;
    while (begin < end && time_[begin] < t_start) ++begin;
    const double velocity = mean_of(speed_, begin, end);
    const double eps = mean_of(eps_, begin, end);
    double min_v = std::numeric_limits<double>::infinity(), max_v = -min_v;
    for (std::size_t k = begin; k < end; ++k) min_v = std::min(min_v, speed_[k]), max_v = std::max(max_v, speed_[k]);
    const double diameter = 2.0 * p.radius[0];
    const double analytic =
        std::isfinite(eps) ? analytic_terminal_velocity(probe.drag(), diameter, p.density[0], eps, probe.fluid()) : NAN;
    results["terminal_velocity"] = velocity;
    results["fluid_fraction_at_particle"] = eps;
    results["analytic_terminal_velocity"] = analytic;
    results["relative_error"] = (velocity - analytic) / analytic;
    results["diameter"] = diameter;
    results["window"] = {t_start, t_end};
    results["window_velocity_range"] = {min_v, max_v};
    results["reached_clearance"] = end < time_.size();
  }

  bool done() const override { return end_at_clearance_ && !height_.empty() && height_.back() < clearance_; }
  FvmCaseRecords fvm_records() const override { return FvmCaseRecords::sphere_in_one_cell; }

  void save(io::CheckpointWriter& out) const override {
    out.array(time_), out.array(speed_), out.array(eps_), out.array(height_);
  }
  void load(io::CheckpointReader& in) override {
    time_ = in.array<double>(), speed_ = in.array<double>(), eps_ = in.array<double>(), height_ = in.array<double>();
  }

 private:
  double steady_fraction_, clearance_;
  bool end_at_clearance_;
  int axis_ = 2;
  double down_ = -1.0, bottom_ = 0.0;
  std::vector<double> time_, speed_, eps_, height_;
};

}  // namespace

std::unique_ptr<CoupledAnalysis> make_single_particle_analysis(const Config& config, const Domain& domain) {
  return std::make_unique<SingleParticleAnalysis>(config, domain);
}

}  // namespace laden::run
