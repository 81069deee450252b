// The per-pair physics of weakly compressible SPH in the locally averaged
// form, separate from the loops that visit pairs and from the threading.
//   eq:continuity-SPH   D rho_a / Dt  = sum_b m_b u_ab . grad_a W_ab
//   eq:momentum-SPH     D u_a / Dt    = - sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
//                                       + sum_b m_b nu (rho_a + rho_b)/(rho_a rho_b)
//                                         r_ab . grad_a W_ab / (r_ab^2 + delta^2) u_ab  + g + f_a/m_a
// rho are superficial densities. With grad_a W_ab = F(r) r_ab both terms are
// antisymmetric in (a, b), so one evaluation serves both particles of a pair.
// Optional density diffusion (delta-SPH, Molteni & Colagrossi 2009) with the
// hydrostatic part taken out (Fourtakas et al. 2019), as DualSPHysics does:
//   D rho_a / Dt += 2 delta h c sum_b V_b psi_ab F,
//   psi_ab = (rho_a - rho_b) - rho0 g . r_ab / c^2
// It damps the odd-even density modes that the continuity equation alone
// never dissipates; delta = 0 (the paper's model) switches it off.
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
  double density;                 // rho_bar; 80 bytes in all
};

struct DensityDiffusion {
  double coefficient = 0.0;  // 2 delta h c
  Vec3 hydrostatic;          // rho0 g / c^2
};

struct PairRate {
  Vec3 acceleration;
  double density_rate = 0.0;
};

// One pair: d = r_a - r_b (minimum image) inside the support. Adds to a and b.
// F = W'(r)/r; viscous_F = F r^2 / (r^2 + delta^2) with delta = 0.1 h; nu the
// kinematic viscosity. The pair loop computes F and viscous_F for a batch of
// pairs first (one square root and one division per pair), then calls this.
template <bool with_diffusion>
inline void add_pair(const PairInput& a, const PairInput& b, const Vec3& d, double F, double viscous_F, double nu,
                     const DensityDiffusion& diffusion, PairRate& rate_a, PairRate& rate_b) {
  const Vec3 u = a.velocity - b.velocity;
  const double u_dot_grad = F * dot(u, d);
  rate_a.density_rate += b.mass * u_dot_grad;
  rate_b.density_rate += a.mass * u_dot_grad;
  if constexpr (with_diffusion) {
    const double psi = diffusion.coefficient * F * (a.density - b.density - dot(diffusion.hydrostatic, d));
    rate_a.density_rate += b.mass * b.inverse_density * psi;
    rate_b.density_rate -= a.mass * a.inverse_density * psi;
  }
  const double pressure = -(a.pressure_over_density2 + b.pressure_over_density2) * F;
  const double viscous = nu * (a.inverse_density + b.inverse_density) * viscous_F;
  const Vec3 s = pressure * d + viscous * u;
  rate_a.acceleration += b.mass * s;
  rate_b.acceleration -= a.mass * s;
}

}  // namespace laden::sph
