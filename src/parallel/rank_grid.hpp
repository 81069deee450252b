// The ranks as a Cartesian grid of boxes over the domain (LAMMPS's
// `processors`): px x py x pz sub-domains of equal size, rank = ix + px (iy +
// py iz). Given, or chosen for N ranks as the factorisation with the least
// sub-domain surface (the halo a rank exchanges), as LAMMPS chooses it.
#pragma once
#include <array>

#include "vec3.hpp"

namespace laden::parallel {

class RankGrid {
 public:
  RankGrid() = default;  // one rank
  // counts: ranks per axis (their product is the rank count); lo/hi: the domain.
  RankGrid(std::array<int, 3> counts, Vec3 lo, Vec3 hi, std::array<bool, 3> periodic, int rank);

  // The factorisation of `ranks` with the least surface of a sub-domain of
  // the box lo-hi (axes beyond `dimension` get 1).
  static std::array<int, 3> choose(int ranks, Vec3 lo, Vec3 hi, int dimension);

  const std::array<int, 3>& counts() const { return counts_; }
  int ranks() const { return counts_[0] * counts_[1] * counts_[2]; }
  int rank() const { return rank_; }
  int coordinate(int axis) const { return coords_[axis]; }
  // The rank next to this one along axis, side -1 or +1 (wrapping on a
  // periodic axis); -1 beyond a non-periodic side.
  int neighbour(int axis, int side) const;
  // Width of a sub-domain along axis, and this rank's box.
  double width(int axis) const { return (hi_[axis] - lo_[axis]) / counts_[axis]; }
  double box_lo(int axis) const;
  double box_hi(int axis) const;
  // Cell of the grid (along one axis) that owns coordinate x; positions
  // outside the domain go to the edge ranks.
  int cell_of(double x, int axis) const;
  int owner_of(const Vec3& x) const;
  bool owns(const Vec3& x) const { return owner_of(x) == rank_; }

 private:
  int rank_of(std::array<int, 3> c) const { return c[0] + counts_[0] * (c[1] + counts_[1] * c[2]); }

  std::array<int, 3> counts_{1, 1, 1}, coords_{0, 0, 0};
  std::array<double, 3> lo_{0, 0, 0}, hi_{1, 1, 1};
  std::array<bool, 3> periodic_{false, false, false};
  int rank_ = 0;
};

}  // namespace laden::parallel
