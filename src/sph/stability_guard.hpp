// Stops a run that has left the range where weakly compressible SPH means
// anything: NaN, a physical density rho_bar / eps off rho0 by more than a set
// fraction, a speed above a set multiple of the sound speed, a particle
// behind a wall or outside the container. Throws NumericalError naming the
// time, the particle and the quantity.
#pragma once
#include <vector>

#include "domain.hpp"
#include "fluid_particles.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct StabilityLimits {
  double max_density_deviation = 0.3;  // |rho_bar/(eps rho0) - 1|
  double max_speed_ratio = 1.0;        // |u| / c
};

void check_stability(const FluidParticles& particles, double time, double reference_density, double sound_speed,
                     const StabilityLimits& limits, const Domain& domain, const std::vector<WallSurface>& walls);

}  // namespace laden::sph
