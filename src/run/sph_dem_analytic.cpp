#include "sph_dem_analytic.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "gravity_ramp.hpp"

namespace laden::run {

namespace {

// Root of an increasing f on (0, hi]: hi doubles until f(hi) > 0, then
// bisection. NaN when f is (a drag law without a reference).
template <class F>
double increasing_root(F f) {
  double lo = 0.0, hi = 1e-3;
  if (std::isnan(f(hi))) return NAN;
  while (f(hi) < 0.0) {
    lo = hi;
    hi *= 2.0;
    if (hi > 1e6) throw std::runtime_error("analytic: no root below 1e6 m/s");
  }
  for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double sphere_volume_of(double diameter) { return std::numbers::pi / 6.0 * diameter * diameter * diameter; }

double layers_drag(const ReferenceDrag& drag, double diameter, const std::vector<SphereLayer>& layers,
                   double superficial_speed, const FluidProperties& fluid) {
  double total = 0.0;
  for (const auto& l : layers)
    total += l.count * drag_over_fraction(drag, diameter, l.fluid_fraction, superficial_speed / l.fluid_fraction, fluid);
  return total;
}

}  // namespace

double drag_over_fraction(const ReferenceDrag& drag, double diameter, double fluid_fraction, double speed,
                          const FluidProperties& fluid) {
  return drag.force(diameter, fluid_fraction, speed, fluid) / fluid_fraction;
}

double analytic_terminal_velocity(const ReferenceDrag& drag, double diameter, double solid_density,
                                  double fluid_fraction, const FluidProperties& fluid) {
  const double weight = (solid_density - fluid.density) * sphere_volume_of(diameter) * fluid.gravity;
  return increasing_root([&](double v) { return drag_over_fraction(drag, diameter, fluid_fraction, v, fluid) - weight; });
}

double analytic_block_flow_velocity(const ReferenceDrag& drag, double diameter,
                                    const std::vector<SphereLayer>& layers, double driving_force,
                                    const FluidProperties& fluid) {
  return increasing_root([&](double u) { return layers_drag(drag, diameter, layers, u, fluid) - driving_force; });
}

double analytic_block_settling_velocity(const ReferenceDrag& drag, double diameter, double solid_density,
                                        const std::vector<SphereLayer>& layers, const FluidProperties& fluid) {
  double count = 0.0;
  for (const auto& l : layers) count += l.count;
  const double weight = count * (solid_density - fluid.density) * sphere_volume_of(diameter) * fluid.gravity;
  return increasing_root([&](double v) { return layers_drag(drag, diameter, layers, v, fluid) - weight; });
}

SettlingCurve integrate_block_settling(const ReferenceDrag& drag, double diameter, double solid_density,
                                       const std::vector<SphereLayer>& layers, const FluidProperties& fluid,
                                       double t_damp, double duration, double dt) {
  double count = 0.0;
  for (const auto& l : layers) count += l.count;
  const double volume = count * sphere_volume_of(diameter);
  const double mass = solid_density * volume;
  const auto acceleration = [&](double t, double v) {
    const double xi = dem::gravity_ramp(t, t_damp);
    return ((solid_density - fluid.density) * volume * fluid.gravity * xi -
            layers_drag(drag, diameter, layers, v, fluid)) / mass;
  };
  SettlingCurve c;
  double t = 0.0, v = 0.0, s = 0.0;
  c.time.push_back(t), c.velocity.push_back(v), c.distance.push_back(s);
  while (t < duration - 0.5 * dt) {
    const double k1 = acceleration(t, v), k2 = acceleration(t + 0.5 * dt, v + 0.5 * dt * k1),
                 k3 = acceleration(t + 0.5 * dt, v + 0.5 * dt * k2), k4 = acceleration(t + dt, v + dt * k3);
    const double v_new = v + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    s += 0.5 * dt * (v + v_new);
    v = v_new;
    t += dt;
    c.time.push_back(t), c.velocity.push_back(v), c.distance.push_back(s);
  }
  return c;
}

}  // namespace laden::run
