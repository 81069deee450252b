#include "wall_pressure_extrapolation.hpp"

#include <algorithm>
#include <cmath>

namespace laden::sph {

namespace {

template <class K>
void extrapolate(const K& kernel, const Domain& domain, const WallParticles& wall,
                 const std::vector<WallSurface>& walls, const WallNeighbours& neighbours, const FluidParticles& fluid,
                 const TaitEquationOfState& eos, const Vec3& gravity, bool floor, WallState& s) {
  const std::size_t count = wall.size();
  const double support2 = kernel.support() * kernel.support();
  const auto& start = neighbours.wall_start();
  const auto& partner = neighbours.wall_partners();
  const double stiffness = eos.stiffness();
  const double rho0 = eos.reference_density;
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < count; ++w) {
    const Vec3 x = wall.position[w];
    double sum_W = 0.0, sum_pW = 0.0, sum_epsW = 0.0;
    Vec3 sum_rho_rW, sum_vW;
    for (std::uint32_t k = start[w]; k < start[w + 1]; ++k) {
      const std::uint32_t f = partner[k];
      const Vec3 r = domain.minimum_image(x - fluid.position[f]);  // r_wf
      const double r2 = norm2(r);
      if (r2 >= support2) continue;
      const double W = kernel.value(std::sqrt(r2));
      const double eps = fluid.fluid_fraction[f];
      sum_W += W;
      sum_pW += fluid.pressure[f] * W;
      sum_rho_rW += (fluid.density[f] / eps * W) * r;
      sum_vW += W * fluid.velocity[f];
      sum_epsW += eps * W;
    }
    const WallSurface& surface = walls[wall.wall[w]];
    const Vec3 v_w = surface.velocity;
    if (!(sum_W > 0.0)) {
      s.pressure[w] = eos.background_pressure;
      s.fluid_fraction[w] = 1.0;
      s.density[w] = rho0;
      s.viscous_velocity[w] = v_w;
      continue;
    }
    const double extrapolated = (sum_pW + dot(gravity, sum_rho_rW)) / sum_W;  // eq. 27, a_w = 0
    const double p = floor ? std::max(0.0, extrapolated) : extrapolated;
    const double eps = sum_epsW / sum_W;
    // Inverse of eq:state (eos.density_at). A wall in tension beyond
    // -rho0 c^2 / gamma has no density, so the pressure is kept where
    // (rho / rho0)^gamma is 1e-3 at least, and the density is that pressure's.
    const double least_pressure = eos.background_pressure + stiffness * (1e-3 - 1.0);
    const double p_w = std::max(p, least_pressure);
    s.pressure[w] = p_w;
    s.fluid_fraction[w] = eps;
    s.density[w] = eps * eos.density_at(p_w);
    const Vec3 v_fluid = (1.0 / sum_W) * sum_vW;
    const Vec3 mirrored = 2.0 * v_w - v_fluid;  // eq. 23
    if (surface.condition == SlipCondition::no_slip) {
      s.viscous_velocity[w] = mirrored;
    } else {
      const Vec3& n = wall.normal[w];
      s.viscous_velocity[w] = v_fluid - dot(v_fluid, n) * n + dot(mirrored, n) * n;
    }
  }
}

}  // namespace

void extrapolate_wall_state(const Kernel& kernel, const Domain& domain, const WallParticles& wall,
                            const std::vector<WallSurface>& walls, const WallNeighbours& neighbours,
                            const FluidParticles& fluid, const TaitEquationOfState& eos, const Vec3& gravity,
                            bool pressure_floor, WallState& state) {
  const std::size_t count = wall.size();
  state.pressure.resize(count);
  state.density.resize(count);
  state.fluid_fraction.resize(count);
  state.viscous_velocity.resize(count);
  std::visit([&](const auto& k) { extrapolate(k, domain, wall, walls, neighbours, fluid, eos, gravity, pressure_floor, state); },
             kernel);
}

}  // namespace laden::sph
