// wall_force: the contact forces the spheres put on DEM walls (wall_loads.hpp),
// summed over the walls named in `walls` (box faces "xlo" .. "zhi", inlets and
// outlets, or a [[walls]] entry's name, plates included), as LIGGGHTS'
// wall/gran force output and CFDEMcoupling's Ergun tutorial read a
// distributor's load. Columns: fx, fy, fz (the sum of the forces on the walls,
// N); normal (the sum over the walls of the force pressing into each,
// -F_w . n_w, n_w pointing into the domain: positive when pressed); contacts
// (the spheres touching them). Instantaneous, at the end of the step; the time
// means of summary.json average them.
#include <algorithm>

#include <fmt/format.h>

#include "monitor_geometry.hpp"
#include "monitor_kinds.hpp"

namespace laden::run {

namespace {

class WallForceMonitor final : public Monitor {
 public:
  WallForceMonitor(std::vector<std::size_t> walls, std::vector<Vec3> normals, std::vector<std::string> names)
      : walls_(std::move(walls)), normals_(std::move(normals)), names_(std::move(names)) {}

  std::vector<std::string> columns() const override { return {"fx", "fy", "fz", "normal", "contacts"}; }

  std::vector<double> measure(const FluidFields*, const dem::ParticleStore*) const override {
    throw std::logic_error("wall_force monitor measured without wall loads");
  }
  bool reads_walls() const override { return true; }
  std::vector<double> measure_walls(const dem::WallLoads& loads) const override {
    Vec3 sum;
    double normal = 0.0, contacts = 0.0;
    for (std::size_t k = 0; k < walls_.size(); ++k) {
      const Vec3& f = loads.force.at(walls_[k]);
      sum += f;
      normal -= dot(f, normals_[k]);
      contacts += double(loads.contacts.at(walls_[k]));
    }
    return {sum.x, sum.y, sum.z, normal, contacts};
  }

  void describe(nlohmann::json& entry) const override { entry["walls"] = names_; }

 private:
  std::vector<std::size_t> walls_;  // indices into Domain::walls
  std::vector<Vec3> normals_;
  std::vector<std::string> names_;
};

}  // namespace

std::unique_ptr<Monitor> make_wall_force_monitor(const Config& table, const MonitorContext& context) {
  const auto& planes = context.domain.walls;
  std::string known;
  for (const auto& w : planes) known += (known.empty() ? "" : ", ") + w.name;
  if (known.empty()) known = "none: the case has no DEM wall";
  require_key(table, "walls", "the names of DEM walls whose loads are summed, e.g. [\"zlo\"]; the case's: " + known);
  const auto names = table.strings("walls");
  if (names.empty()) table.fail("walls", "at least one DEM wall name; the case's: " + known);
  std::vector<std::size_t> walls;
  std::vector<Vec3> normals;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(k), names[k]) !=
        names.begin() + static_cast<std::ptrdiff_t>(k))
      table.fail("walls", fmt::format("each wall named once (\"{}\" is given twice)", names[k]));
    bool found = false;
    for (std::size_t w = 0; w < planes.size(); ++w)
      if (planes[w].name == names[k]) walls.push_back(w), normals.push_back(planes[w].normal), found = true;
    if (!found)
      table.fail("walls", fmt::format("names of DEM walls (\"{}\" is none: an open or periodic face has no "
                                      "contacts); the case's: {}",
                                      names[k], known));
  }
  return std::make_unique<WallForceMonitor>(std::move(walls), std::move(normals), names);
}

}  // namespace laden::run
