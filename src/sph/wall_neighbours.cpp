#include "wall_neighbours.hpp"

#include <omp.h>

namespace laden::sph {

WallNeighbours::WallNeighbours(const Domain& domain, std::span<const Vec3> wall_positions, double reach)
    : domain_(domain), reach_(reach), wall_count_(wall_positions.size()), cells_(domain, reach) {
  cells_.build(wall_positions);
}

void WallNeighbours::build(std::span<const Vec3> fluid) {
  const std::size_t n = fluid.size();
  fluid_start_.assign(n + 1, 0);
  // Count, then fill: each particle's partners in the CellList's order.
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    std::uint32_t count = 0;
    cells_.for_each_near(fluid[a], reach_, [&](std::uint32_t, const Vec3&, double) { ++count; });
    fluid_start_[a + 1] = count;
  }
  for (std::size_t a = 0; a < n; ++a) fluid_start_[a + 1] += fluid_start_[a];
  fluid_partner_.resize(fluid_start_[n]);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    std::uint32_t k = fluid_start_[a];
    cells_.for_each_near(fluid[a], reach_, [&](std::uint32_t w, const Vec3&, double) { fluid_partner_[k++] = w; });
  }
  // Transpose, fluid particles in increasing order for each wall particle.
  wall_start_.assign(wall_count_ + 1, 0);
  for (const std::uint32_t w : fluid_partner_) ++wall_start_[w + 1];
  for (std::size_t w = 0; w < wall_count_; ++w) wall_start_[w + 1] += wall_start_[w];
  wall_partner_.resize(fluid_partner_.size());
  std::vector<std::uint32_t> next(wall_start_.begin(), wall_start_.end() - 1);
  for (std::size_t a = 0; a < n; ++a)
    for (std::uint32_t k = fluid_start_[a]; k < fluid_start_[a + 1]; ++k)
      wall_partner_[next[fluid_partner_[k]]++] = static_cast<std::uint32_t>(a);
}

}  // namespace laden::sph
