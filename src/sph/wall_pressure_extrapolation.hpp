// The state of the fixed wall particles of Adami, Hu & Adams (2012),
// extrapolated each evaluation from the fluid by a Shepard (kernel-weighted)
// interpolation over the fluid neighbours f of each wall particle w:
//   p_w   = [ sum_f p_f W_wf + (g - a_w) . sum_f rho_f r_wf W_wf ] / sum_f W_wf      (their eq. 27)
//   v~_w  = sum_f v_f W_wf / sum_f W_wf                                             (eq. 22)
//   rho_w = rho0 [ (p_w - B) / (rho0 c^2 / gamma) + 1 ]^(1/gamma)   (inverse of eq:state, with B)
// r_wf = r_w - r_f; rho_f the physical density rho_bar_f / eps_f; a_w = 0
// (walls here move at constant velocity). The wall's fluid fraction is the
// Shepard mean of eps_f, its superficial density eps_w rho_w.
// The velocity a wall particle shows the viscous terms, with v_w the wall's
// own velocity (walls[].velocity; the continuity equation sees v_w itself):
//   no-slip:   u_w = 2 v_w - v~_w                                               (eq. 23)
//   free-slip: u_w = v~_w,t + (2 v_w - v~_w)_n  (no shear; the normal part mirrored)
// With the floor on (sph.wall.pressure_floor, the default) p_w is kept at or
// above 0: at a free surface (B = 0) a thin layer or jet along a wall has
// p_f near 0, and above it (a ceiling, the upper part of a side wall) the
// body-force term of eq. 27 makes p_w negative, so the wall would pull the
// fluid onto itself; in the dam break a jet then reached the tank's lid.
// (adami_walls.cpp floors the fluid particle's pressure in the wall pairs too.)
// A wall particle without fluid neighbours keeps p = B and rho = eps rho0
// (it interacts with no one).
#pragma once
#include <vector>

#include "equation_of_state.hpp"
#include "fluid_particles.hpp"
#include "kernel.hpp"
#include "wall_neighbours.hpp"
#include "wall_particles.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct WallState {
  std::vector<double> pressure;
  std::vector<double> density;         // superficial, eps_w rho_w
  std::vector<double> fluid_fraction;  // eps_w
  std::vector<Vec3> viscous_velocity;  // u_w of the viscous terms
};

void extrapolate_wall_state(const Kernel& kernel, const Domain& domain, const WallParticles& wall,
                            const std::vector<WallSurface>& walls, const WallNeighbours& neighbours,
                            const FluidParticles& fluid, const TaitEquationOfState& eos, const Vec3& gravity,
                            bool pressure_floor, WallState& state);

}  // namespace laden::sph
