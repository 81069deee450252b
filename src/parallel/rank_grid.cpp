#include "rank_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace laden::parallel {

RankGrid::RankGrid(std::array<int, 3> counts, Vec3 lo, Vec3 hi, std::array<bool, 3> periodic, int rank)
    : counts_(counts), lo_{lo.x, lo.y, lo.z}, hi_{hi.x, hi.y, hi.z}, periodic_(periodic), rank_(rank) {
  for (int c : counts_)
    if (c < 1) throw std::invalid_argument("RankGrid: every axis needs at least one rank");
  if (rank < 0 || rank >= ranks()) throw std::invalid_argument("RankGrid: rank beyond the grid");
  coords_[0] = rank % counts_[0];
  coords_[1] = (rank / counts_[0]) % counts_[1];
  coords_[2] = rank / (counts_[0] * counts_[1]);
  for (int a = 0; a < 3; ++a) {
    cuts_[a].resize(static_cast<std::size_t>(counts_[a]) + 1);
    for (int k = 0; k <= counts_[a]; ++k)
      cuts_[a][static_cast<std::size_t>(k)] =
          k == counts_[a] ? hi_[a] : lo_[a] + (hi_[a] - lo_[a]) / counts_[a] * k;
  }
}

double RankGrid::width(int axis) const {
  double narrowest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < cuts_[axis].size(); ++k)
    narrowest = std::min(narrowest, cuts_[axis][k + 1] - cuts_[axis][k]);
  return narrowest;
}

void RankGrid::set_cuts(int axis, std::vector<double> cuts) {
  if (cuts.size() != cuts_[axis].size() || cuts.front() != lo_[axis] || cuts.back() != hi_[axis] ||
      !std::is_sorted(cuts.begin(), cuts.end()))
    throw std::invalid_argument("RankGrid::set_cuts: cut planes from lo to hi, increasing, one per boundary");
  cuts_[axis] = std::move(cuts);
}

std::array<int, 3> RankGrid::choose(int ranks, Vec3 lo, Vec3 hi, int dimension) {
  const double length[3] = {hi.x - lo.x, hi.y - lo.y, hi.z - lo.z};
  std::array<int, 3> best{ranks, 1, 1};
  double best_surface = std::numeric_limits<double>::infinity();
  for (int px = 1; px <= ranks; ++px) {
    if (ranks % px) continue;
    for (int py = 1; py <= ranks / px; ++py) {
      if ((ranks / px) % py) continue;
      const int pz = ranks / px / py;
      if (dimension < 3 && pz != 1) continue;
      const double a = length[0] / px, b = length[1] / py, c = length[2] / pz;
      const double surface = dimension < 3 ? a + b : a * b + b * c + a * c;
      if (surface < best_surface * (1.0 - 1e-12)) {
        best_surface = surface;
        best = {px, py, pz};
      }
    }
  }
  return best;
}

int RankGrid::direction_to(int cell, int axis) const {
  const int mine = coords_[axis], count = counts_[axis];
  if (cell == mine) return 0;
  if (!periodic_[axis]) return cell < mine ? -1 : 1;
  const int ahead = ((cell - mine) % count + count) % count;
  return ahead <= count / 2 ? 1 : -1;
}

int RankGrid::neighbour(int axis, int side) const {
  std::array<int, 3> c = coords_;
  c[axis] += side;
  if (c[axis] < 0 || c[axis] >= counts_[axis]) {
    if (!periodic_[axis]) return -1;
    c[axis] = (c[axis] + counts_[axis]) % counts_[axis];
  }
  return rank_of(c);
}

double RankGrid::box_lo(int axis) const { return cuts_[axis][static_cast<std::size_t>(coords_[axis])]; }
double RankGrid::box_hi(int axis) const { return cuts_[axis][static_cast<std::size_t>(coords_[axis]) + 1]; }

int RankGrid::cell_of(double x, int axis) const {
  if (counts_[axis] == 1) return 0;
  if (!(x >= cuts_[axis][1])) return 0;  // also NaN
  // The last cut k with cuts[k] <= x, among the inner ones.
  const auto& c = cuts_[axis];
  const auto it = std::upper_bound(c.begin() + 1, c.end() - 1, x);
  return static_cast<int>(it - c.begin()) - 1;
}

int RankGrid::owner_of(const Vec3& x) const { return rank_of({cell_of(x.x, 0), cell_of(x.y, 1), cell_of(x.z, 2)}); }

}  // namespace laden::parallel
