#include "stability_guard.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::sph {

namespace {

// The particle, and the wall nearest to it with its signed distance (negative:
// behind the wall's surface).
std::string where(const FluidParticles& p, std::size_t a, const Domain& domain, const std::vector<WallSurface>& walls) {
  const Vec3& x = p.position[a];
  std::string text = fmt::format("fluid particle {} at ({:.6g}, {:.6g}, {:.6g}) m", p.id[a], x.x, x.y, x.z);
  const WallSurface* nearest = nullptr;
  double distance = 0.0;
  if (is_finite(x))
    for (const auto& w : walls) {
      const double d = w.tangent_plane(x, domain).distance;
      if (!nearest || std::abs(d) < std::abs(distance)) nearest = &w, distance = d;
    }
  if (nearest) text += fmt::format(", {:.4g} mm from wall '{}'", 1e3 * distance, nearest->name);
  return text;
}

}  // namespace

void check_stability(const FluidParticles& p, double time, double rho0, double c, const StabilityLimits& limits,
                     const Domain& domain, const std::vector<WallSurface>& walls) {
  const std::size_t n = p.owned();
  // Find the first offending particle (lowest index) so the message is reproducible.
  std::size_t bad = std::numeric_limits<std::size_t>::max();
#pragma omp parallel for reduction(min : bad) schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    const double ratio = p.density[a] / (p.fluid_fraction[a] * rho0);
    const double speed = norm(p.velocity[a]);
    const bool finite = std::isfinite(ratio) && is_finite(p.velocity[a]) && is_finite(p.position[a]);
    if (!finite || std::abs(ratio - 1.0) > limits.max_density_deviation || speed > limits.max_speed_ratio * c ||
        !domain.inside(p.position[a]))
      bad = std::min(bad, a);
  }
  if (bad != std::numeric_limits<std::size_t>::max()) {
    const std::size_t a = bad;
    const double rho = p.density[a] / p.fluid_fraction[a];
    const double speed = norm(p.velocity[a]);
    const std::string at = fmt::format("t = {:.9g} s: {}", time, where(p, a, domain, walls));
    if (!std::isfinite(rho) || !is_finite(p.velocity[a]) || !is_finite(p.position[a]))
      throw NumericalError(fmt::format("{}: density {} kg/m^3, velocity ({}, {}, {}) m/s is not finite", at, rho,
                                       p.velocity[a].x, p.velocity[a].y, p.velocity[a].z));
    if (std::abs(rho / rho0 - 1.0) > limits.max_density_deviation)
      throw NumericalError(fmt::format("{}: density {:.6g} kg/m^3 is outside rho0 (1 +- {}) = [{:.6g}, {:.6g}] "
                                       "(sph.guard.max_density_deviation); reduce the time step or raise sph.sound_speed",
                                       at, rho, limits.max_density_deviation,
                                       rho0 * (1 - limits.max_density_deviation),
                                       rho0 * (1 + limits.max_density_deviation)));
    if (speed > limits.max_speed_ratio * c)
      throw NumericalError(fmt::format("{}: speed {:.6g} m/s exceeds {} x sound speed {} m/s "
                                       "(sph.guard.max_speed_ratio); raise sph.sound_speed",
                                       at, speed, limits.max_speed_ratio, c));
    throw NumericalError(fmt::format("{}: left the container", at));
  }
  // Behind a wall (through it): the ghost model can no longer hold the particle.
  for (std::size_t a = 0; a < n; ++a)
    for (const auto& w : walls)
      if (w.tangent_plane(p.position[a], domain).distance < 0.0)
        throw NumericalError(
            fmt::format("t = {:.9g} s: {} passed through wall '{}'", time, where(p, a, domain, walls), w.name));
}

std::optional<std::string> fast_flow_warning(const FluidParticles& p, double time, double c,
                                             const StabilityLimits& limits, const Domain& domain,
                                             const std::vector<WallSurface>& walls) {
  if (!(limits.warn_speed_ratio > 0.0)) return std::nullopt;
  const std::size_t n = p.owned();
  double fastest = 0.0;
  std::size_t at = 0;
  for (std::size_t a = 0; a < n; ++a) {
    const double speed = norm(p.velocity[a]);
    if (speed > fastest) fastest = speed, at = a;
  }
  if (!(fastest > limits.warn_speed_ratio * c)) return std::nullopt;
  const double ratio = fastest / c;
  return fmt::format("t = {:.9g} s: max |u| / c = {:#.4g} ({:.4g} m/s, {}) passed {} (sph.guard.warn_speed_ratio): "
                     "density errors grow as (u/c)^2 = {:.2g}; set sph.sound_speed to at least {:.4g} m/s "
                     "(now {:.4g})",
                     time, ratio, fastest, where(p, at, domain, walls), limits.warn_speed_ratio, ratio * ratio,
                     fastest / limits.warn_speed_ratio, c);
}

}  // namespace laden::sph
