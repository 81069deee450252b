#include "wall_loads.hpp"

namespace laden::dem {

WallLoads wall_loads(const ContactPairList& list, std::size_t wall_count) {
  WallLoads loads;
  loads.force.assign(wall_count, Vec3{});
  loads.contacts.assign(wall_count, 0);
  const auto wall_index = list.wall_index();
  const auto& touching = list.wall_touching();
  const auto& on_sphere = list.wall_force();
  for (std::size_t c = 0; c < wall_index.size(); ++c) {
    if (!touching[c]) continue;
    const std::size_t w = wall_index[c];
    loads.force[w] -= on_sphere[c];  // action and reaction
    ++loads.contacts[w];
  }
  return loads;
}

}  // namespace laden::dem
