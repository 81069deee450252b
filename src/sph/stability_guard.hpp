// Stops a run that has left the range where weakly compressible SPH means
// anything: NaN, a physical density rho_bar / eps off rho0 by more than a set
// fraction, a speed above a set multiple of the sound speed, a particle
// behind a wall or outside the container. Throws NumericalError naming the
// time, the particle, the quantity, and the nearest wall with the particle's
// distance to it. Also tells when the flow leaves the weakly compressible
// range (max |u| / c above a set ratio, 0.1 by the usual rule: density
// errors grow as (u/c)^2), so the user can raise the sound speed.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "domain.hpp"
#include "fluid_particles.hpp"
#include "wall_surface.hpp"

namespace laden::sph {

struct StabilityLimits {
  double max_density_deviation = 0.3;  // |rho_bar/(eps rho0) - 1|
  double max_speed_ratio = 1.0;        // |u| / c
  double warn_speed_ratio = 0.1;       // max |u| / c above which fast_flow_warning speaks (0: never)
};

void check_stability(const FluidParticles& particles, double time, double reference_density, double sound_speed,
                     const StabilityLimits& limits, const Domain& domain, const std::vector<WallSurface>& walls);

// A warning text when max |u| / c exceeds limits.warn_speed_ratio: the time,
// the fastest particle, the ratio, and the sound speed that brings it back
// to the ratio; nullopt otherwise.
std::optional<std::string> fast_flow_warning(const FluidParticles& particles, double time, double sound_speed,
                                             const StabilityLimits& limits, const Domain& domain,
                                             const std::vector<WallSurface>& walls);

}  // namespace laden::sph
