// The loads the spheres put on the DEM's walls (every plane of Domain::walls:
// box faces, inlets and outlets, DEM-only plates), as LIGGGHTS' wall/gran
// force output and CFDEMcoupling's Ergun tutorial read them: per wall, the sum
// over its touching spheres of the contact force the sphere exerts on the
// wall, the opposite of the wall's force on the sphere (normal and tangential,
// eq:ContactSum's wall terms), as the contact loop left them at the end of the
// last step. A bed resting on a plate puts its weight on it: N m g' down.
#pragma once
#include <cstddef>
#include <vector>

#include "contact_pair_list.hpp"
#include "vec3.hpp"

namespace laden::dem {

struct WallLoads {
  std::vector<Vec3> force;             // on wall w from the spheres, N (Domain::walls order)
  std::vector<std::size_t> contacts;   // spheres touching wall w
};

// From the contact list's wall candidates; wall_count = Domain::walls.size().
WallLoads wall_loads(const ContactPairList& list, std::size_t wall_count);

}  // namespace laden::dem
