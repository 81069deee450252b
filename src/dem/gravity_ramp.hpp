// Gravity on a solid with the start-up ramp of Adami et al. (2012), as the
// paper applies it: eq:f_g_damping with the factor xi(t) of eq:t_damp.
//   F_g = V g [rho_amb + (rho_s - rho_amb) xi(t)]
// rho_amb is the density of the surrounding medium (the fluid density rho_f
// when coupled, 0 for DEM alone).
#pragma once
#include <cmath>
#include <numbers>

#include "vec3.hpp"

namespace laden::dem {

// eq:t_damp: xi rises smoothly from 0 at t = 0 to 1 at t = t_damp; 1 after
// that, and always 1 when t_damp = 0 (no ramp).
inline double gravity_ramp(double t, double t_damp) {
  if (t_damp <= 0.0 || t >= t_damp) return 1.0;
  if (t <= 0.0) return 0.0;
  return 0.5 * (std::sin(std::numbers::pi * (-0.5 + t / t_damp)) + 1.0);
}

// Time integral of xi from 0 to t: the speed of a free fall is g * this.
inline double gravity_ramp_integral(double t, double t_damp) {
  if (t_damp <= 0.0) return t;
  const double T = t_damp;
  const double tr = std::fmin(t, T);
  const double ramp = 0.5 * (tr - T / std::numbers::pi * std::sin(std::numbers::pi * tr / T));
  return ramp + (t > T ? t - T : 0.0);
}

// Second time integral of xi from 0 to t: the drop of a free fall is g * this.
inline double gravity_ramp_double_integral(double t, double t_damp) {
  if (t_damp <= 0.0) return 0.5 * t * t;
  const double T = t_damp;
  const double pi = std::numbers::pi;
  const double tr = std::fmin(t, T);
  const double ramp = 0.5 * (0.5 * tr * tr + (T / pi) * (T / pi) * (std::cos(pi * tr / T) - 1.0));
  if (t <= T) return ramp;
  const double s = t - T;
  return ramp + gravity_ramp_integral(T, T) * s + 0.5 * s * s;
}

// eq:f_g_damping for one sphere of volume V and density rho_s.
inline Vec3 ramped_gravity_force(const Vec3& g, double volume, double rho_s, double rho_amb, double xi) {
  return g * (volume * (rho_amb + (rho_s - rho_amb) * xi));
}

}  // namespace laden::dem
