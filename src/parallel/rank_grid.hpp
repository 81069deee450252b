// The ranks as a Cartesian grid of boxes over the domain (LAMMPS's
// `processors`): px x py x pz sub-domains, rank = ix + px (iy + py iz).
// Given, or chosen for N ranks as the factorisation with the least
// sub-domain surface (the halo a rank exchanges), as LAMMPS chooses it. The
// cut planes start evenly spaced; a load balance may move them along each
// axis (LAMMPS's `balance shift`), the grid's topology staying the same.
#pragma once
#include <array>
#include <vector>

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
  bool periodic(int axis) const { return periodic_[axis]; }
  // The rank next to this one along axis, side -1 or +1 (wrapping on a
  // periodic axis); -1 beyond a non-periodic side.
  int neighbour(int axis, int side) const;
  // The narrowest sub-domain along axis, and this rank's box.
  double width(int axis) const;
  // The cut planes along axis: counts()[axis] + 1 of them, from lo to hi.
  const std::vector<double>& cuts(int axis) const { return cuts_[axis]; }
  // Moves the inner cut planes (InputError-free: the caller keeps them
  // increasing; std::invalid_argument otherwise).
  void set_cuts(int axis, std::vector<double> cuts);
  double box_lo(int axis) const;
  double box_hi(int axis) const;
  // Cell of the grid (along one axis) that owns coordinate x; positions
  // outside the domain go to the edge ranks.
  int cell_of(double x, int axis) const;
  int owner_of(const Vec3& x) const;
  // Which way along axis the grid cell `cell` lies from this rank: -1, 0 or
  // +1 (the shorter way round on a periodic axis).
  int direction_to(int cell, int axis) const;
  bool owns(const Vec3& x) const { return owner_of(x) == rank_; }

 private:
  int rank_of(std::array<int, 3> c) const { return c[0] + counts_[0] * (c[1] + counts_[1] * c[2]); }

  std::array<int, 3> counts_{1, 1, 1}, coords_{0, 0, 0};
  std::array<double, 3> lo_{0, 0, 0}, hi_{1, 1, 1};
  std::array<std::vector<double>, 3> cuts_{std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0},
                                           std::vector<double>{0.0, 1.0}};
  std::array<bool, 3> periodic_{false, false, false};
  int rank_ = 0;
};

}  // namespace laden::parallel
