// The per-pair physics of weakly compressible SPH in the locally averaged
// form and the records it reads and writes; the pair loop of
// pair_lanes_body.hpp evaluates these terms a pack of pairs at a time.
//   eq:continuity-SPH   D rho_a / Dt  = sum_b m_b u_ab . grad_a W_ab
//   eq:momentum-SPH     D u_a / Dt    = - sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
//                                       + sum_b m_b nu (rho_a + rho_b)/(rho_a rho_b)
//                                         r_ab . grad_a W_ab / (r_ab^2 + delta^2) u_ab  + g + f_a/m_a
// rho are superficial densities. With grad_a W_ab = F(r) r_ab both terms are
// antisymmetric in (a, b), so one evaluation serves both particles of a pair.
// Optional density diffusion (delta-SPH, Molteni & Colagrossi 2009) with the
// hydrostatic part taken out (Fourtakas et al. 2019), adapted to the
// superficial-density form: the diffused quantity is the physical density
// rho_bar/eps (which eq:state makes uniform at rest whatever eps is), and the
// flux between a and b is weighted by the mean fluid fraction of the pair,
// so the term is the discrete div(eps grad(rho_bar/eps)):
//   D rho_bar_a / Dt += 2 delta h c sum_b eps_ab V_b psi_ab F,
//   psi_ab = (rho_bar_a/eps_a - rho_bar_b/eps_b) - rho0 g . r_ab / c^2,
//   eps_ab = (eps_a + eps_b) / 2,  V_b = m_b / rho_bar_b,
// g without its components along periodic axes (rate_evaluator.cpp).
// Antisymmetric (sum_a V_a D rho_bar_a/Dt = 0). With eps = 1 it is the
// Molteni-Colagrossi term as DualSPHysics writes it. It damps the odd-even
// density modes that the continuity equation alone never dissipates;
// delta = 0 (the paper's model) switches it off.
// Optional artificial viscosity (Monaghan 1992), the dissipation Robinson et
// al. (2014) added to SPH-DEM against the pressure fluctuations the paper's
// conclusions report: for approaching pairs (u_ab . r_ab < 0),
//   D u_a/Dt += - sum_b m_b Pi_ab grad_a W_ab,
//   Pi_ab = - alpha c h mu_ab / rho_ab,  mu_ab = u_ab . r_ab / (r_ab^2 + 0.01 h^2),
// rho_ab the pair's mean superficial density; alpha = 0 (the paper's model)
// switches it off. Antisymmetric like the pressure term, so momentum is kept.
#pragma once
#include "vec3.hpp"

namespace laden::sph {

// What the pair loop reads of a particle, packed for locality.
struct PairInput {
  Vec3 position;
  Vec3 velocity;
  double pressure_over_density2;  // p / rho_bar^2
  double inverse_density;         // 1 / rho_bar
  double mass;
  double physical_density;        // rho_bar / eps
  double fluid_fraction;          // eps; 88 bytes in all
  double superficial_density() const { return fluid_fraction * physical_density; }
};

struct DensityDiffusion {
  double coefficient = 0.0;  // 2 delta h c
  Vec3 hydrostatic;          // rho0 g / c^2
};

struct ArtificialViscosity {
  double coefficient = 0.0;  // alpha c h
  double eta2 = 0.0;         // 0.01 h^2
};

struct PairRate {
  Vec3 acceleration;
  double density_rate = 0.0;
};

}  // namespace laden::sph
