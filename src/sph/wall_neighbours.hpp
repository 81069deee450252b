// The fluid-wall pairs of the Adami et al. (2012) wall model: for each fluid
// particle the wall particles within the reach (support plus the fluid
// list's skin), found with the shared CellList over the fixed wall
// particles, and the same pairs seen from each wall particle (the transpose,
// for the extrapolation of the wall's pressure). Rebuilt with the fluid's
// pair list, from the same positions, so a restart rebuilds the same lists.
// Both lists are in cell order, so results do not depend on threads.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "cell_list.hpp"
#include "domain.hpp"

namespace laden::sph {

class WallNeighbours {
 public:
  WallNeighbours(const Domain& domain, std::span<const Vec3> wall_positions, double reach);

  void build(std::span<const Vec3> fluid_positions);

  // Wall partners of fluid particle a: indices [fluid_start()[a], fluid_start()[a + 1]) of fluid_partners().
  const std::vector<std::uint32_t>& fluid_start() const { return fluid_start_; }
  const std::vector<std::uint32_t>& fluid_partners() const { return fluid_partner_; }
  // Fluid partners of wall particle w, the same pairs.
  const std::vector<std::uint32_t>& wall_start() const { return wall_start_; }
  const std::vector<std::uint32_t>& wall_partners() const { return wall_partner_; }
  std::size_t pair_count() const { return fluid_partner_.size(); }

 private:
  Domain domain_;
  double reach_;
  std::size_t wall_count_;
  CellList cells_;
  std::vector<std::uint32_t> fluid_start_, fluid_partner_, wall_start_, wall_partner_;
};

}  // namespace laden::sph
