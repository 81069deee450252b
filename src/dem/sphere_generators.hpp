// Generators that fill a ParticleStore: lattice blocks (the paper's porous
// block of 21 x 21 x 10 spheres, optionally one rigid clump or fixed) and
// single spheres.
#pragma once
#include <array>
#include <cstdint>

#include "particle_store.hpp"

namespace laden::dem {

struct BlockSpec {
  Vec3 origin;                  // centre of the first sphere
  std::array<int, 3> counts{1, 1, 1};
  Vec3 spacing;                 // centre distance along x, y, z
  double radius = 0.0;
  double density = 0.0;
  Vec3 velocity;
  Vec3 angular_velocity;        // of a clump about its centre; of each sphere otherwise
  bool fixed = false;
  std::int32_t clump = no_clump;  // clump index of every sphere, or none
  double jitter = 0.0;          // random offset, fraction of the gap between spheres
  std::uint64_t seed = 1;
};

// Appends counts[0] * counts[1] * counts[2] spheres, x fastest.
void add_block(ParticleStore& particles, const BlockSpec& block);

}  // namespace laden::dem
