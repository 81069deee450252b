// Fluid set-up: particles on a lattice filling boxes. Each box has its own
// spacing s (the porous-block case needs a lower superficial density inside
// the block); along each axis the box holds round(L / s) particles, centred in
// cells of L / round(L / s), so a box between two walls has its outer layers
// half a cell from them and a periodic box tiles without a seam. Where boxes
// overlap, the later box wins. A point the predicate rejects (inside an
// obstacle) is left out.
#pragma once
#include <cmath>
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

// Superficial density of a point of a box of spacing s in a fluid of spacing
// dx: rho0 (dx / s)^D (the porous block's lower density inside the block).
inline double lattice_density(double reference_density, double dx, const LatticePoint& point, int dimension) {
  return reference_density * std::pow(dx / point.spacing, dimension);
}

std::vector<LatticePoint> fill_lattice(const std::vector<FillBox>& boxes, int dimension,
                                       const std::function<bool(const Vec3&)>& keep);

}  // namespace laden::sph
