#include "lattice.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace laden::sph {

namespace {

bool inside_box(const Vec3& x, const FillBox& box, int dimension) {
  for (int a = 0; a < dimension; ++a)
    if (x[a] < box.lo[a] || x[a] >= box.hi[a]) return false;
  return true;
}

}  // namespace

std::vector<LatticePoint> fill_lattice(const std::vector<FillBox>& boxes, int dimension,
                                       const std::function<bool(const Vec3&)>& keep) {
  std::vector<LatticePoint> points;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const FillBox& box = boxes[b];
    if (!(box.spacing > 0.0)) throw std::invalid_argument("fill_lattice: spacing must be positive");
    int count[3] = {1, 1, 1};
    double side[3] = {1.0, 1.0, 1.0};
    double volume = 1.0;
    for (int a = 0; a < dimension; ++a) {
      const double L = box.hi[a] - box.lo[a];
      if (!(L > 0.0)) throw std::invalid_argument("fill_lattice: empty box");
      count[a] = std::max(1, static_cast<int>(std::lround(L / box.spacing)));
      side[a] = L / count[a];
      volume *= side[a];
    }
    for (int k = 0; k < count[2]; ++k)
      for (int j = 0; j < count[1]; ++j)
        for (int i = 0; i < count[0]; ++i) {
          Vec3 x{box.lo.x + (i + 0.5) * side[0], box.lo.y + (j + 0.5) * side[1],
                 dimension == 3 ? box.lo.z + (k + 0.5) * side[2] : box.lo.z};
          bool replaced = false;
          for (std::size_t later = b + 1; later < boxes.size() && !replaced; ++later)
            replaced = inside_box(x, boxes[later], dimension);
          if (replaced || (keep && !keep(x))) continue;
          points.push_back({x, volume, box.spacing});
        }
  }
  return points;
}

}  // namespace laden::sph
