// A 2D box of side L, periodic along x and y: the domain the SPH unit tests
// run their lattices in.
#pragma once

#include "domain.hpp"

namespace laden::sph::test {

inline Domain periodic_box_2d(double L) {
  Domain d;
  d.dimension = 2;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{L, L, 0};
  d.periodic = {true, true, false};
  return d;
}

}  // namespace laden::sph::test
