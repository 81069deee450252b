// The fixed wall particles of the Adami et al. (2012) wall model: a lattice
// of spacing dx filling the layers behind every wall the fluid sees, as deep
// as the kernel support, built once from the geometry (the Domain's planes
// and [[sph.cylinders]], the same surfaces the DEM uses; nothing of it is
// saved in a checkpoint).
//
// Planes: one lattice for the whole container, aligned with the fluid's
// fill (points at lo + (i + 1/2) s along each axis, s = L / round(L / dx),
// the spacing sph.fill gives a box filling the container), extended by the
// support beyond every non-periodic face. A point is a wall particle when it
// lies behind at least one wall plane (or inside a cylinder) and within the
// support of the fluid side of all of them, so a corner is filled once.
// Cylinders: rings of radius R - (m + 1/2) dx inside the surface, each
// with round(2 pi r / dx) points (alternate rings offset by half a point),
// repeated along the axis on the container's lattice in 3D; a ring point
// behind a plane is left to the plane's lattice.
#pragma once
#include <cstdint>
#include <vector>

#include "domain.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct WallParticles {
  std::vector<Vec3> position;
  std::vector<Vec3> normal;           // unit, towards the fluid (of the nearest wall)
  std::vector<std::uint32_t> wall;    // index of the nearest wall among the walls given
  double volume = 0.0;                // V_w = dx^D (the lattice cell)
  std::size_t size() const { return position.size(); }
};

// plane_z: the z of the fluid particles in 2D (ignored in 3D).
WallParticles build_wall_particles(const Domain& domain, const std::vector<WallSurface>& walls, double spacing,
                                   double support, double plane_z);

}  // namespace laden::sph
