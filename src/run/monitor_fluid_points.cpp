// probe and line: fluid fields at points (FluidFields::at). Columns per point
// i (from 0): ux_i, uy_i, uz_i, p_i, eps_i, and rho_i (the physical density
// rho_bar / eps) where the fluid has its own density (SPH).
#include <fmt/format.h>

#include "monitor_geometry.hpp"
#include "monitor_kinds.hpp"

namespace laden::run {

namespace {

class FluidPointsMonitor final : public Monitor {
 public:
  FluidPointsMonitor(std::vector<Vec3> points, bool with_density)
      : points_(std::move(points)), with_density_(with_density) {}

  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      for (const char* q : {"ux", "uy", "uz", "p", "eps"}) c.push_back(fmt::format("{}_{}", q, i));
      if (with_density_) c.push_back(fmt::format("rho_{}", i));
    }
    return c;
  }

  std::vector<double> measure(const FluidFields* fluid, const dem::ParticleStore*) const override {
    if (!fluid) throw std::logic_error("probe monitor observed without a fluid");
    std::vector<double> v;
    for (const Vec3& x : points_) {
      const FluidPointValues f = fluid->at(x);
      v.insert(v.end(), {f.velocity.x, f.velocity.y, f.velocity.z, f.pressure, f.fluid_fraction});
      if (with_density_) v.push_back(f.density);
    }
    return v;
  }

  void describe(nlohmann::json& entry) const override {
    entry["points"] = nlohmann::json::array();
    for (const Vec3& x : points_) entry["points"].push_back({x.x, x.y, x.z});
  }

 private:
  std::vector<Vec3> points_;
  bool with_density_;
};

}  // namespace

std::unique_ptr<Monitor> make_probe_monitor(const Config& table, const MonitorContext& context) {
  require_key(table, "points", "an array of points [[x, y, z], ...] inside the domain");
  const auto points = table.vec3s("points");
  if (points.empty()) table.fail("points", "at least one point [[x, y, z], ...]");
  for (std::size_t i = 0; i < points.size(); ++i)
    check_point_inside(table, "points", points[i], context.domain, fmt::format("point {}", i));
  return std::make_unique<FluidPointsMonitor>(points, context.fluid_method == "sph");
}

std::unique_ptr<Monitor> make_line_monitor(const Config& table, const MonitorContext& context) {
  require_key(table, "from", "the first point [x, y, z] of the line, inside the domain");
  require_key(table, "to", "the last point [x, y, z] of the line, inside the domain");
  const Vec3 from = table.vec3("from"), to = table.vec3("to");
  check_point_inside(table, "from", from, context.domain, "the point");
  check_point_inside(table, "to", to, context.domain, "the point");
  const auto n = table.has("n") ? static_cast<std::size_t>(table.integer("n")) : std::size_t{11};
  if (n > 100000) table.fail("n", "at most 100000 points");
  std::vector<Vec3> points(n);
  for (std::size_t i = 0; i < n; ++i) points[i] = from + (double(i) / double(n - 1)) * (to - from);
  points.back() = to;
  return std::make_unique<FluidPointsMonitor>(points, context.fluid_method == "sph");
}

}  // namespace laden::run
