#include "adami_walls.hpp"

#include <algorithm>
#include <cmath>

namespace laden::sph {

AdamiWalls::AdamiWalls(const Kernel& kernel, const Domain& domain, const std::vector<WallSurface>& walls,
                       WallParticles particles, double reach, const RateParameters& parameters)
    : kernel_(kernel),
      domain_(domain),
      walls_(walls),
      particles_(std::move(particles)),
      neighbours_(domain, particles_.position, reach),
      parameters_(parameters) {}

void AdamiWalls::build(std::span<const Vec3> fluid_positions) { neighbours_.build(fluid_positions); }

namespace {

struct WallTermConstants {
  double support2, nu, delta2, r_floor;
  DensityDiffusion diffusion;       // as the fluid's pairs (density_diffusion_terms)
  ArtificialViscosity artificial;   // as the fluid's pairs (artificial_viscosity_terms)
  double volume;        // V_w
  bool pressure_floor;  // p_a and p_w at or above 0 in the wall pairs
};

template <class K>
void wall_rates(const K& kernel, const Domain& domain, const std::vector<WallSurface>& walls, const WallParticles& wall,
                const WallState& s, const WallNeighbours& neighbours, const WallTermConstants& c, FluidParticles& p) {
  const std::size_t n = p.owned();
  const auto& start = neighbours.fluid_start();
  const auto& partner = neighbours.fluid_partners();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) {
    if (start[a] == start[a + 1]) continue;
    const Vec3 xa = p.position[a], ua = p.velocity[a];
    const double rho_a = p.density[a], eps_a = p.fluid_fraction[a];
    // With the floor, the fluid's own tension does not pull it onto the wall either.
    const double p_a = c.pressure_floor ? std::max(p.pressure[a], 0.0) : p.pressure[a];
    const double p_rho2_a = p_a / (rho_a * rho_a);
    double drho = 0.0;
    Vec3 acc;
    for (std::uint32_t k = start[a]; k < start[a + 1]; ++k) {
      const std::uint32_t w = partner[k];
      const Vec3 d = domain.minimum_image(xa - wall.position[w]);  // r_aw
      const double r2 = norm2(d);
      if (r2 >= c.support2) continue;
      const double r = std::max(std::sqrt(r2), c.r_floor);
      const double F = kernel.gradient_over_r(r);  // grad_a W_aw = F r_aw
      const double rho_w = s.density[w], eps_w = s.fluid_fraction[w];
      const double m_w = rho_w * c.volume;
      // Continuity with the wall's own velocity v_w (walls[].velocity).
      drho += m_w * F * dot(ua - walls[wall.wall[w]].velocity, d);
      if (c.diffusion.coefficient > 0.0) {
        const double psi = rho_a / eps_a - rho_w / eps_w - dot(c.diffusion.hydrostatic, d);
        drho += c.volume * c.diffusion.coefficient * 0.5 * (eps_a + eps_w) * F * psi;
      }
      // Momentum: pressure, artificial viscosity, Morris viscosity.
      const Vec3 u = ua - s.viscous_velocity[w];
      const double u_dot_d = dot(u, d);
      double pressure = -(p_rho2_a + s.pressure[w] / (rho_w * rho_w)) * F;
      if (c.artificial.coefficient > 0.0 && u_dot_d < 0.0)
        pressure += c.artificial.coefficient * u_dot_d / ((r2 + c.artificial.eta2) * 0.5 * (rho_a + rho_w)) * F;
      const double viscous = c.nu * (1.0 / rho_a + 1.0 / rho_w) * F * r2 / (r2 + c.delta2);
      acc += m_w * (pressure * d + viscous * u);
    }
    p.density_rate[a] += drho;
    p.acceleration[a] += acc;
  }
}

}  // namespace

void AdamiWalls::add_rates(FluidParticles& fluid) {
  const auto& r = parameters_;
  extrapolate_wall_state(kernel_, domain_, particles_, walls_, neighbours_, fluid, r.eos, r.gravity, r.wall_pressure_floor, state_);
  const double h = kernel_smoothing_length(kernel_);
  const double support = kernel_support(kernel_);
  WallTermConstants c;
  c.support2 = support * support;
  c.nu = r.kinematic_viscosity;
  c.delta2 = r.delta_ratio * r.delta_ratio * h * h;
  c.r_floor = 1e-9 * h;
  c.diffusion = density_diffusion_terms(r, domain_, h);
  c.artificial = artificial_viscosity_terms(r, h);
  c.volume = particles_.volume;
  c.pressure_floor = r.wall_pressure_floor;
  std::visit([&](const auto& k) { wall_rates(k, domain_, walls_, particles_, state_, neighbours_, c, fluid); }, kernel_);
}

}  // namespace laden::sph
