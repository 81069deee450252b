#include "sph_plane_fold.hpp"

#include <cmath>

namespace laden::coupling {

DemOnlyPlaneFold::DemOnlyPlaneFold(const Domain& domain, double support) : domain_(domain), support_(support) {
  for (const WallPlane& wall : domain.walls) {
    if (wall.kind != WallKind::none) continue;
    Plane p{wall.point, wall.normal};
    for (int a = 0; a < 3; ++a)
      if (domain.periodic[a] && std::abs(wall.normal[a]) == 1.0) {
        p.periodic_axis = a;
        p.length = domain.hi[a] - domain.lo[a];
      }
    planes_.push_back(p);
  }
}

double DemOnlyPlaneFold::distance(const Plane& p, const Vec3& x) const {
  double d = dot(x - p.point, p.normal);
  if (p.periodic_axis >= 0) d -= p.length * std::nearbyint(d / p.length);  // the nearest image of the plane
  return d;
}

bool DemOnlyPlaneFold::near(const Vec3& x) const {
  for (const Plane& p : planes_)
    if (std::abs(distance(p, x)) < support_) return true;
  return false;
}

}  // namespace laden::coupling
