// Solid surfaces the fluid sees through the ghost wall model: the container's
// planes (the same planes the DEM uses, from the Domain) and cylindrical
// obstacles. The ghost model only needs, at a fluid particle, the tangent
// plane of the surface nearest to it: its signed distance and normal. A
// cylinder is treated as the plane tangent to it at the closest point, as the
// paper did for the lattice of cylinders.
#pragma once
#include <string>
#include <vector>

#include "domain.hpp"

namespace laden::sph {

enum class SlipCondition { no_slip, free_slip };

struct TangentPlane {
  double distance = 0.0;  // signed: > 0 on the fluid side
  Vec3 normal;            // unit, pointing into the fluid
};

struct WallSurface {
  enum class Shape { plane, cylinder };
  std::string name;
  Shape shape = Shape::plane;
  SlipCondition condition = SlipCondition::no_slip;
  Vec3 velocity;  // u_bc of eq:bound-vel-visco and eq:bound-vel-cont
  // plane
  Vec3 point, normal;
  // cylinder (fluid outside)
  Vec3 center, axis{0.0, 0.0, 1.0};
  double radius = 0.0;

  TangentPlane tangent_plane(const Vec3& x, const Domain& domain) const {
    if (shape == Shape::plane) return {dot(x - point, normal), normal};
    Vec3 d = domain.minimum_image(x - center);
    d -= dot(d, axis) * axis;
    const double r = norm(d);
    if (r == 0.0) return {-radius, Vec3{1.0, 0.0, 0.0}};
    return {r - radius, d / r};
  }
};

// The Domain's no-slip and free-slip planes as fluid walls (open faces are
// not walls; periodic faces are not listed by the Domain).
std::vector<WallSurface> walls_from_domain(const Domain& domain);

WallSurface make_cylinder(std::string name, const Vec3& center, const Vec3& axis, double radius,
                          SlipCondition condition, const Vec3& velocity);

}  // namespace laden::sph
