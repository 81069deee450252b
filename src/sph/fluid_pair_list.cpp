#include "fluid_pair_list.hpp"

#include <omp.h>

#include <algorithm>

#include "cell_list.hpp"

namespace laden::sph {

FluidPairList::FluidPairList(const Domain& domain, double support, double skin)
    : domain_(domain), support_(support), skin_(skin) {}

void FluidPairList::build(std::span<const Vec3> positions, const std::vector<WallSurface>& walls,
                          std::size_t owned) {
  const std::size_t n = positions.size();
  owned = std::min(owned, n);
  ++version_;
  reference_.assign(positions.begin(), positions.end());
  CellList cells(domain_, reach());  // checks the periodic lengths
  // Cells of half the reach: the 5 x 5 x 5 stencil covers 15.6 reach^3
  // instead of the 27 reach^3 of 3 x 3 x 3 cells of the reach. The points in
  // cell order as coordinate arrays, and each neighbour cell's periodic shift,
  // so the distance loop has no minimum-image branches.
  CellList fine(domain_, 0.5 * reach());
  const bool stencil = fine.cell_stencil_fits(reach());
  if (stencil) fine.build(reference_);
  else cells.build(reference_);
  const auto cell_order = stencil ? fine.order() : cells.order();
  order_.assign(cell_order.begin(), cell_order.end());
  rank_.assign(n, 0);
  for (std::size_t k = 0; k < n; ++k) rank_[order_[k]] = static_cast<std::uint32_t>(k);
  const CellList::OrderedCoordinates sorted = stencil ? fine.ordered_coordinates() : CellList::OrderedCoordinates{};
  const double *sx = sorted.x.data(), *sy = sorted.y.data(), *sz = sorted.z.data();
  // By sorted index: a halo copy (only pairs with an owned partner are
  // listed); empty on one rank, which has none.
  const bool any_copy = owned < n;
  std::vector<std::uint8_t> copy(any_copy ? n : 0, 0);
  for (std::size_t k = 0; k < copy.size(); ++k) copy[k] = order_[k] >= owned ? 1 : 0;

  // Each thread gathers the partners of a contiguous block of sorted
  // particles; the blocks are then concatenated in order, so the list does
  // not depend on the number of threads.
  const double reach2 = reach() * reach();
  std::vector<std::uint32_t> count(n, 0);
  const int threads = omp_get_max_threads();
  std::vector<std::vector<std::uint32_t>> block_partners(threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    auto& local = block_partners[t];
    local.reserve((hi - lo) * 64);
    std::vector<std::uint32_t> found;
    for (std::size_t a = lo; a < hi; ++a) {
      found.clear();
      const Vec3 xa = reference_[order_[a]];
      const bool copy_a = any_copy && copy[a];
      if (stencil) {
        fine.for_each_cell_near(xa, reach(), [&](std::uint32_t first, std::uint32_t last, const Vec3& shift) {
          // A cell is a range of sorted indices: only those above a.
          const double px = xa.x - shift.x, py = xa.y - shift.y, pz = xa.z - shift.z;
          for (std::uint32_t k = std::max<std::uint32_t>(first, static_cast<std::uint32_t>(a + 1)); k < last; ++k) {
            const double dx = px - sx[k], dy = py - sy[k], dz = pz - sz[k];
            if (dx * dx + dy * dy + dz * dz < reach2 && !(copy_a && copy[k])) found.push_back(k);
          }
        });
      } else {
        cells.for_each_near(xa, reach(), [&](std::uint32_t b, const Vec3&, double r2) {
          if (rank_[b] > a && r2 < reach2 && !(copy_a && copy[rank_[b]])) found.push_back(rank_[b]);
        });
      }
      // In cell order (deterministic: it depends on the positions only).
      count[a] = static_cast<std::uint32_t>(found.size());
      local.insert(local.end(), found.begin(), found.end());
    }
  }
  start_.assign(n + 1, 0);
  for (std::size_t a = 0; a < n; ++a) start_[a + 1] = start_[a] + count[a];
  partner_.clear();
  partner_.reserve(start_[n]);
  for (int t = 0; t < threads; ++t) partner_.insert(partner_.end(), block_partners[t].begin(), block_partners[t].end());

  contacts_.clear();
  for (std::size_t a = 0; a < owned; ++a)
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (walls[w].tangent_plane(reference_[a], domain_).distance < reach())
        contacts_.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(w)});

  wall_particles_.clear();
  contact_start_.clear();
  for (std::size_t c = 0; c < contacts_.size(); ++c) {
    if (c > 0 && contacts_[c - 1].particle == contacts_[c].particle) continue;
    const std::uint32_t a = contacts_[c].particle;
    wall_particles_.push_back(a);
    contact_start_.push_back(static_cast<std::uint32_t>(c));
  }
  contact_start_.push_back(static_cast<std::uint32_t>(contacts_.size()));
}

bool FluidPairList::needs_rebuild(std::span<const Vec3> positions) const {
  if (positions.size() != reference_.size()) return true;
  const double limit2 = 0.25 * skin_ * skin_;
  const std::size_t n = positions.size();
  int moved = 0;
#pragma omp parallel for reduction(| : moved) schedule(static)
  for (std::size_t a = 0; a < n; ++a)
    if (norm2(domain_.minimum_image(positions[a] - reference_[a])) > limit2) moved = 1;
  return moved != 0;
}

}  // namespace laden::sph
