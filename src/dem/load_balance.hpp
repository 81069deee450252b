// Load balance of a decomposed DEM run, LAMMPS's `balance shift` on a
// Cartesian rank grid: along each cut axis the cut planes move so that every
// slab of ranks holds the same share of the work, measured per sphere as
// 1 + its candidate pairs (the pair loop is most of a step). The grid's
// topology stays; the planes keep each box at least `min_width` wide. Since
// every sum runs in id order, the results do not change, only who computes
// them.
#pragma once
#include <array>
#include <span>

#include "communicator.hpp"
#include "rank_grid.hpp"
#include "vec3.hpp"

namespace laden::dem {

// Collective: every rank passes its owned spheres' positions and work, and
// every rank ends with the same cut planes.
void balance_cuts(parallel::RankGrid& grid, const parallel::Communicator& comm, std::span<const Vec3> positions,
                  std::span<const double> work, const std::array<double, 3>& min_width);

// Largest rank's work over the mean (1: balanced). Collective.
double work_imbalance(const parallel::Communicator& comm, double my_work);

}  // namespace laden::dem
