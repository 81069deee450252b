// Verlet pair list for the fluid: every pair (a, b) with a < b closer than
// the kernel support plus a skin, stored once (a half list in CSR form) and
// built with the shared CellList. It is rebuilt when some particle has moved
// more than half the skin since the last build, so between rebuilds the list
// still holds every pair inside the support. The wall contacts (particle,
// surface) within the same reach are built alongside.
// The pairs are held in cell order: the particles sorted by the cell of the
// build's cell list (order(): sorted index k -> particle, rank(): particle
// -> k), a < b and partners() in that sorted index space, so a particle's
// partners lie in a few runs of consecutive indices and the pair loop, which
// works on data copied into that order (rate_evaluator.cpp), reads them from
// neighbouring memory however the particles have mixed. The particles
// themselves, their ids and everything written out stay in their own order.
// The wall contacts are in particle indices.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "domain.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct WallContact {
  std::uint32_t particle;
  std::uint32_t wall;
};

class FluidPairList {
 public:
  FluidPairList(const Domain& domain, double support, double skin);

  // Builds pairs and wall contacts for these positions and remembers them.
  // Positions from `owned` on are halo copies (fluid_exchange.hpp): no pair
  // of two copies and no wall contact of a copy is listed.
  void build(std::span<const Vec3> positions, const std::vector<WallSurface>& walls,
             std::size_t owned = static_cast<std::size_t>(-1));
  // True when a particle moved more than half the skin since the last build.
  bool needs_rebuild(std::span<const Vec3> positions) const;

  // Sorted index k -> particle, and particle -> k (see above).
  const std::vector<std::uint32_t>& order() const { return order_; }
  const std::vector<std::uint32_t>& rank() const { return rank_; }
  // Partners of the particle of sorted index a, as sorted indices.
  std::span<const std::uint32_t> partners(std::size_t a) const {
    return {partner_.data() + start_[a], partner_.data() + start_[a + 1]};
  }
  const std::vector<std::uint32_t>& starts() const { return start_; }
  const std::vector<std::uint32_t>& partner_indices() const { return partner_; }
  // Sorted by particle (its own index), then by wall index.
  const std::vector<WallContact>& wall_contacts() const { return contacts_; }
  // The particles with wall contacts, each once, in order; the q-th one's
  // contacts are [contact_start(q), contact_start(q + 1)).
  const std::vector<std::uint32_t>& wall_particles() const { return wall_particles_; }
  std::size_t contact_start(std::size_t q) const { return contact_start_[q]; }
  const std::vector<Vec3>& reference_positions() const { return reference_; }
  std::size_t pair_count() const { return partner_.size(); }
  double reach() const { return support_ + skin_; }
  double skin() const { return skin_; }
  // Counts the builds: a changed value means a changed list.
  std::uint64_t version() const { return version_; }

 private:
  Domain domain_;
  double support_, skin_;
  std::vector<Vec3> reference_;       // positions at the last build
  std::vector<std::uint32_t> order_, rank_;
  std::vector<std::uint32_t> start_;  // size n + 1, by sorted index
  std::vector<std::uint32_t> partner_;
  std::vector<WallContact> contacts_;
  std::vector<std::uint32_t> wall_particles_, contact_start_;
  std::uint64_t version_ = 0;
};

}  // namespace laden::sph
