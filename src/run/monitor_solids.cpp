// solids: statistics of a set of spheres (monitor_solids_statistics.hpp).
// Columns: n; x_mean, y_mean, z_mean (centre of mass), x_min .. z_min,
// x_max .. z_max of the centres; vx_mean .. vz_max likewise of the velocities;
// ke_translation, ke_rotation, ke; top (the highest sphere surface along the
// bed direction); level (below which `fraction` of the solid volume lies)
// when fraction is given; and surface (the bed's surface from its
// solids-fraction profile, bed_surface_level) when surface = true. The bed direction is `axis` ("z" up, "-z" down, ...),
// by default against solids.gravity (its largest component).
#include <cmath>

#include <fmt/format.h>

#include "monitor_kinds.hpp"
#include "monitor_solids_statistics.hpp"

namespace laden::run {

namespace {

class SolidsMonitor final : public Monitor {
 public:
  SolidsMonitor(SphereSelection selection, BedDirection direction, std::optional<double> fraction, bool surface)
      : selection_(selection), direction_(direction), fraction_(fraction), surface_(surface) {}

  std::vector<std::string> columns() const override {
    std::vector<std::string> c = {"n"};
    for (const char* q : {"", "v"})
      for (const char* stat : {"mean", "min", "max"})
        for (const char* axis : {"x", "y", "z"}) c.push_back(fmt::format("{}{}_{}", q, axis, stat));
    c.insert(c.end(), {"ke_translation", "ke_rotation", "ke", "top"});
    if (fraction_) c.push_back("level");
    if (surface_) c.push_back("surface");
    return c;
  }

  std::vector<double> measure(const FluidFields*, const dem::ParticleStore* solids) const override {
    if (!solids) throw std::logic_error("solids monitor observed without spheres");
    const SolidsStatistics s = solids_statistics(*solids, selection_, direction_, fraction_, surface_);
    std::vector<double> v = {double(s.count)};
    for (const Vec3* q : {&s.mean_position, &s.min_position, &s.max_position, &s.mean_velocity, &s.min_velocity,
                          &s.max_velocity})
      v.insert(v.end(), {q->x, q->y, q->z});
    v.insert(v.end(), {s.translational_energy, s.rotational_energy, s.translational_energy + s.rotational_energy,
                       s.top});
    if (fraction_) v.push_back(s.level);
    if (surface_) v.push_back(s.surface);
    return v;
  }

  void describe(nlohmann::json& entry) const override {
    std::string direction = direction_.sign < 0 ? "-" : "";
    direction += "xyz"[direction_.axis];  // appended: GCC 12's false -Wrestrict on "-" + std::string&&
    entry["bed_direction"] = direction;
    if (fraction_) entry["fraction"] = *fraction_;
  }

 private:
  SphereSelection selection_;
  BedDirection direction_;
  std::optional<double> fraction_;
  bool surface_;
};

BedDirection bed_direction(const Config& table, const Config& config) {
  if (table.has("axis")) {
    const std::string& name = table.string("axis");
    return {name.back() - 'x', name.front() == '-' ? -1.0 : 1.0};
  }
  const Vec3 g = config.vec3("solids.gravity");
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(g[a]) > std::abs(g[axis])) axis = a;
  if (g[axis] == 0.0)
    table.fail("axis", "a direction of the bed height (\"x\", \"y\", \"z\", \"-x\", \"-y\", \"-z\"): solids.gravity "
                       "is zero, so there is no default against gravity");
  return {axis, g[axis] < 0.0 ? 1.0 : -1.0};
}

}  // namespace

std::unique_ptr<Monitor> make_solids_monitor(const Config& table, const MonitorContext& context) {
  SphereSelection selection = sphere_selection_from_config(table, context.config, context.domain);
  const BedDirection direction = bed_direction(table, context.config);
  std::optional<double> fraction;
  if (table.has("fraction")) fraction = table.real("fraction");
  const bool surface = table.has("surface") && table.boolean("surface");
  return std::make_unique<SolidsMonitor>(selection, direction, fraction, surface);
}

}  // namespace laden::run
