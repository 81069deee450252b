#include "sph_dem_analysis.hpp"

#include <algorithm>
#include <cmath>

namespace laden::run {

void declare_coupled_analysis_keys(Schema& s) {
  s.string("coupling.analysis.kind", "none", "analysis of a coupled case")
      .one_of({"none", "single_particle", "porous_block_flow", "porous_block_settling"});
  s.real("coupling.analysis.steady_fraction", 0.5,
         "single_particle: the last fraction of the fall before the bottom clearance that is averaged; "
         "porous_block_flow: the last fraction of the flow time that is averaged")
      .range(0.01, 1.0);
  s.real("coupling.analysis.bottom_clearance", 0.02,
         "the averaging window ends when the lowest sphere surface comes this close to the bottom wall, m")
      .non_negative();
  s.boolean("coupling.analysis.end_at_clearance", false,
            "single_particle: end the run when the sphere's lowest point reaches the bottom clearance (the "
            "averaging window ends there anyway)");
  s.real("coupling.analysis.steady_after", 1.0,
         "porous_block_settling: the averaging window starts this long after release, s")
      .non_negative();
  s.real("coupling.analysis.plane", 0.03, "porous_block_flow: level of the horizontal plane of the mean velocity, m");
  s.reals("coupling.analysis.levels", {0.01, 0.255},
          "porous_block_settling: pressure levels 1 (below the block) and 2 (above), m")
      .size(2);
  s.real("coupling.analysis.slab", 0.00533, "thickness of the fluid slab averaged at a plane or level, m").positive();
}

std::unique_ptr<CoupledAnalysis> make_coupled_analysis(const Config& config, const Domain& domain) {
  const auto& kind = config.string("coupling.analysis.kind");
  if (kind == "single_particle") return make_single_particle_analysis(config, domain);
  if (kind == "porous_block_flow") return make_porous_block_flow_analysis(config, domain);
  if (kind == "porous_block_settling") return make_porous_block_settling_analysis(config, domain);
  return nullptr;
}

int gravity_axis(const Vec3& g) {
  int axis = 2;
  for (int a = 0; a < 3; ++a)
    if (std::abs(g[a]) > std::abs(g[axis])) axis = a;
  return axis;
}

SphereLayers sphere_layers(const dem::ParticleStore& p, int axis) {
  std::vector<std::pair<double, std::int64_t>> by_level;
  for (std::size_t i = 0; i < p.owned(); ++i) by_level.push_back({p.position[i][axis], p.id[i]});
  std::sort(by_level.begin(), by_level.end());
  SphereLayers layers;
  double tolerance = 0.0;
  for (std::size_t i = 0; i < p.owned(); ++i) tolerance = std::max(tolerance, p.radius[i]);
  for (const auto& [level, id] : by_level) {
    if (layers.level.empty() || level - layers.level.back() > tolerance) {
      layers.level.push_back(level);
      layers.ids.emplace_back();
    }
    layers.ids.back().push_back(id);
  }
  return layers;
}

double mean_of(const std::vector<double>& values, std::size_t from, std::size_t to) {
  to = std::min(to, values.size());
  if (from >= to) return std::nan("");
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += values[k];
  return sum / static_cast<double>(to - from);
}

}  // namespace laden::run
