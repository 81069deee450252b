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

DemOnlyPlaneFold::NearPlanes DemOnlyPlaneFold::near_planes(const Vec3& x) const {
  NearPlanes near;
  for (const Plane& p : planes_) {
    double d = dot(x - p.point, p.normal);
    if (p.periodic_axis >= 0) d -= p.length * std::nearbyint(d / p.length);  // the nearest image of the plane
    if (!(std::abs(d) < support_) || near.count == max_near) continue;
    near.normal[near.count] = p.normal;
    near.distance[near.count] = d;
    ++near.count;
  }
  return near;
}

}  // namespace laden::coupling
