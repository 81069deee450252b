// The wall treatments of the SPH fluid, chosen by name (sph.wall.model):
//   ghost: the paper's private ghosts per fluid particle (ghost_lattice.hpp);
//   adami: fixed wall particles whose pressure is extrapolated from the
//          fluid, the generalised wall boundary condition of Adami, Hu &
//          Adams 2012, J. Comput. Phys. 231:7057 (adami_walls.hpp).
#pragma once
#include <string>
#include <vector>

namespace laden::sph {

enum class WallModel { ghost, adami };

inline const std::vector<std::string>& wall_model_names() {
  static const std::vector<std::string> names = {"ghost", "adami"};
  return names;
}

}  // namespace laden::sph
