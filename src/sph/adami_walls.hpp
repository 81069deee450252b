// The generalised wall boundary condition of Adami, Hu & Adams (2012,
// J. Comput. Phys. 231:7057), sph.wall.model = "adami": fixed wall
// particles (wall_particles.hpp) whose pressure, density and velocity are
// extrapolated from the fluid each evaluation (wall_pressure_extrapolation.hpp)
// and which then act on each fluid particle a as fluid partners b = w do in
// the fluid's own pair terms (pair_terms.hpp), with m_w = rho_w V_w:
//   continuity:  D rho_a/Dt += m_w (u_a - v_w) . grad_a W_aw
//   delta-SPH:   D rho_a/Dt += 2 delta h c eps_aw V_w F_aw [(rho_a/eps_a - rho_w/eps_w) - rho0 g . r_aw / c^2]
//   momentum:    D u_a/Dt   += - m_w (p_a/rho_a^2 + p_w/rho_w^2) grad_a W_aw
//                              + m_w nu (rho_a + rho_w)/(rho_a rho_w) r_aw . grad_a W_aw / (r_aw^2 + delta^2) (u_a - u_w)
//                              - m_w Pi_aw grad_a W_aw   (artificial viscosity, with u_a - u_w)
// u_w the wall's viscous velocity (eq. 23, or the free-slip form), v_w its
// own velocity. The wall particles are not integrated. The fluid-wall pairs
// are a separate scalar pass after the fluid's pair loop, one fluid
// particle per iteration, so the results do not depend on threads.
#pragma once
#include <span>
#include <vector>

#include "fluid_particles.hpp"
#include "kernel.hpp"
#include "rate_evaluator.hpp"
#include "wall_neighbours.hpp"
#include "wall_particles.hpp"
#include "wall_pressure_extrapolation.hpp"

namespace laden::sph {

class AdamiWalls {
 public:
  // reach: the fluid pair list's support plus skin.
  AdamiWalls(const Kernel& kernel, const Domain& domain, const std::vector<WallSurface>& walls,
             WallParticles particles, double reach, const RateParameters& parameters);

  // With the fluid pair list, from the same positions.
  void build(std::span<const Vec3> fluid_positions);
  // Extrapolates the wall state from the fluid (its pressures set) and adds
  // the wall terms to the fluid's rates.
  void add_rates(FluidParticles& fluid);

  const WallParticles& particles() const { return particles_; }
  const WallState& state() const { return state_; }
  std::size_t pair_count() const { return neighbours_.pair_count(); }

 private:
  Kernel kernel_;
  Domain domain_;
  std::vector<WallSurface> walls_;
  WallParticles particles_;
  WallNeighbours neighbours_;
  RateParameters parameters_;
  WallState state_;
};

}  // namespace laden::sph
