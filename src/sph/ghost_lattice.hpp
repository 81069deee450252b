// The paper's wall model (section "No-slip and No-penetration boundary
// model"): every step, each fluid particle a within its kernel support of a
// wall gets its own ghost particles, filling the part of its support behind
// the wall. The ghosts are not stored; their contributions are summed directly.
//
// Construction (docs/sph.md): the ghosts of a are the points of a lattice of
// spacing dx anchored at a and aligned with the wall's tangent frame
// (t1, n, t2), r_k = r_a + dx (i t1 + j n + k t2), that lie behind the wall
// (d_a + j dx < 0) and inside the support (|r_k - r_a| < support). A ghost
// carries volume dx^D, the density and fluid fraction of a, and the pressure
// of a extrapolated hydrostatically along the normal,
//   p_k = p_a + rho_a (g . n) (n . (r_k - r_a)),
// so a fluid at rest on a wall is in equilibrium. Its velocity relative to a
// is eq:bound-vel-visco in the viscous term and eq:bound-vel-cont in the
// continuity equation, with d_k = -(d_a + j dx) and d_a kept above a small
// floor against the division. Because the offsets are fixed, W and grad W of
// every ghost are tabulated once.
//
// Near several walls (a corner), a ghost behind an earlier wall of the
// particle's contact list belongs to that wall and is skipped for the later
// ones, so the corner is filled once.
#pragma once
#include <vector>

#include "kernel.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct GhostOffset {
  double i, j, k;      // lattice coordinates in the wall frame (t1, n, t2), times dx
  double gradient;     // F(r) = W'(r)/r, grad_a W_ak = F (r_a - r_k)
  double viscous;      // F r^2 / (r^2 + delta^2), the Morris factor of eq:momentum-SPH
};

class GhostLattice {
 public:
  // delta_ratio: delta / h in the viscous term (the paper: 0.1).
  GhostLattice(const Kernel& kernel, double spacing, int dimension, double delta_ratio);

  double spacing() const { return dx_; }
  double ghost_volume() const { return volume_; }
  int dimension() const { return dimension_; }
  // Offsets of the layer j = -(m + 1) are [layer_start(m), layer_start(m + 1)).
  std::size_t layers() const { return layer_start_.size() - 1; }
  std::size_t layer_start(std::size_t m) const { return layer_start_[std::min(m, layers())]; }
  const std::vector<GhostOffset>& offsets() const { return offsets_; }

 private:
  double dx_, volume_;
  int dimension_;
  std::vector<GhostOffset> offsets_;       // sorted by layer, j = -1 first
  std::vector<std::size_t> layer_start_;
};

// Orthonormal tangents of a wall normal; in 2D t2 is zero (x-y plane).
void tangent_frame(const Vec3& normal, int dimension, Vec3& t1, Vec3& t2);

struct GhostParticleState {
  Vec3 velocity;
  double density;   // superficial, rho_bar_a
  double pressure;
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
// the walls listed before this one for the same particle (corner ownership).
void add_wall_ghosts(const GhostLattice& lattice, const GhostParticleState& a, const TangentPlane& plane,
                     const WallSurface& wall, const TangentPlane* earlier, int earlier_count,
                     const GhostPhysics& physics, GhostRates& rates);

}  // namespace laden::sph
