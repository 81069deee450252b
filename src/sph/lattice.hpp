// Fluid set-up: particles on a lattice filling boxes. Each box has its own
// spacing s (the porous-block case needs a lower superficial density inside
// the block); along each axis the box holds round(L / s) particles, centred in
// cells of L / round(L / s), so a box between two walls has its outer layers
// half a cell from them and a periodic box tiles without a seam. Where boxes
// overlap, the later box wins. A point the predicate rejects (inside an
// obstacle) is left out.
#pragma once
#include <functional>
#include <vector>

#include "vec3.hpp"

namespace laden::sph {

struct FillBox {
  Vec3 lo, hi;
  double spacing = 0.0;
};

struct LatticePoint {
  Vec3 position;
  double cell_volume;  // product of the actual cell sides (area in 2D)
  double spacing;      // the box's nominal spacing s
};

std::vector<LatticePoint> fill_lattice(const std::vector<FillBox>& boxes, int dimension,
                                       const std::function<bool(const Vec3&)>& keep);

}  // namespace laden::sph
