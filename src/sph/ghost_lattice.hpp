// The paper's wall model (section "No-slip and No-penetration boundary
// model"): every step, each fluid particle a within its kernel support of a
// wall gets its own ghost particles, filling the part of its support behind
// the wall. The ghosts are not stored; their contributions are summed directly.
//
// Construction (docs/sph.md): the ghosts of a lie on a lattice of spacing dx
// aligned with the wall's tangent frame (t1, n, t2), anchored at a along the
// wall and at the wall along the normal:
//   r_k = r_a - (d_a + (m + 1/2) dx) n + dx (i t1 + k t2),   m = 0, 1, ...
// keeping the points inside the support, |r_k - r_a| < support. A particle
// half a spacing from the wall sees its mirror lattice. Anchoring the layers
// at the wall (not at the particle) keeps the ghost set continuous in d_a: a
// lattice anchored at the particle gains a whole layer just behind the wall
// each time d_a crosses a multiple of dx, and the jump in force pumps energy
// into particles that move normal to the wall. A ghost carries volume dx^D,
// the density and fluid fraction of a, and the pressure of a extrapolated
// along the normal as the wall's momentum balance demands (Adami et al. 2012)
// and along the wall with the pressure gradient of the fluid at a,
//   p_k = p_a + rho_a (g . n) (n . (r_k - r_a)) + (grad p_a)_t . (r_k - r_a),
// so a fluid at rest is in equilibrium on floors and side walls alike, while
// a body force balanced by viscosity (Poiseuille) leaves the ghosts' pressure
// flat. (grad p_a)_t comes from a renormalised kernel gradient over the fluid
// neighbours of a. Its velocity relative to a
// is eq:bound-vel-visco in the viscous term and eq:bound-vel-cont in the
// continuity equation, with d_k = (m + 1/2) dx and d_a kept above a small
// floor against the division.
//
// Near several walls (a corner), a ghost behind an earlier wall of the
// particle's contact list belongs to that wall and is skipped for the later
// ones, so the corner is filled once. Along the normal of another wall at
// right angles the lattice is anchored at that wall as well (points half a
// spacing off it), so no lattice point ever sits on a wall plane and the
// ghost set stays continuous as the particle moves along the corner.
#pragma once
#include <vector>

#include "kernel.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct TangentialOffset {
  double i, k;      // along t1 and t2, m
  double squared;   // i^2 + k^2
};

class GhostLattice {
 public:
  // delta_ratio: delta / h in the viscous term (the paper: 0.1).
  GhostLattice(const Kernel& kernel, double spacing, int dimension, double delta_ratio);

  double spacing() const { return dx_; }
  double ghost_volume() const { return volume_; }
  int dimension() const { return dimension_; }
  double support() const { return support_; }
  double delta2() const { return delta2_; }
  const Kernel& kernel() const { return kernel_; }
  // Offsets within the support along the wall, by increasing distance.
  const std::vector<TangentialOffset>& offsets() const { return offsets_; }

 private:
  Kernel kernel_;
  double dx_, volume_, support_, delta2_;
  int dimension_;
  std::vector<TangentialOffset> offsets_;
};

// Orthonormal tangents of a wall normal; in 2D t2 is zero (x-y plane).
void tangent_frame(const Vec3& normal, int dimension, Vec3& t1, Vec3& t2);

struct GhostParticleState {
  Vec3 velocity;
  double density;   // superficial, rho_bar_a
  double pressure;
  Vec3 pressure_gradient;  // of the fluid at a; only its tangential part is used
};

struct GhostPhysics {
  double kinematic_viscosity;
  Vec3 gravity;
  double min_distance;  // floor of d_a in the factor 1 + d_k / d_a, m
};

struct GhostRates {
  double density_rate = 0.0;
  Vec3 acceleration;
};

// Adds the ghosts of one particle for one wall. earlier: tangent planes of
// the walls listed before this one for the same particle (corner ownership);
// others: the tangent planes of all its other walls (corner anchoring).
void add_wall_ghosts(const GhostLattice& lattice, const GhostParticleState& a, const TangentPlane& plane,
                     const WallSurface& wall, const TangentPlane* earlier, int earlier_count,
                     const TangentPlane* others, int other_count, const GhostPhysics& physics, GhostRates& rates);

}  // namespace laden::sph
