#include "drag_di_felice.hpp"

#include <cmath>
#include <numbers>

namespace laden::coupling {

double DiFeliceDrag::drag_coefficient(double reynolds) {
  const double s = 0.63 + 4.8 / std::sqrt(reynolds);
  return s * s;
}

double DiFeliceDrag::chi(double reynolds) {
  if (!(reynolds > 0.0)) return 3.7;
  const double t = 1.5 - std::log10(reynolds);
  return 3.7 - 0.65 * std::exp(-0.5 * t * t);
}

DragResult DiFeliceDrag::evaluate(const DragInput& in) const {
  DragResult out;
  const double speed = norm(in.relative_velocity);
  const double nu = in.fluid_viscosity / in.fluid_density;
  const double d = in.diameter, eps = in.fluid_fraction;
  out.reynolds = eps * speed * d / nu;
  // C_d |u_r| = (0.63 sqrt|u_r| + 4.8 sqrt(nu / (eps d)))^2   (eq:DiFelice_DragCoef times |u_r|)
  const double root = 0.63 * std::sqrt(speed) + 4.8 * std::sqrt(nu / (eps * d));
  const double cd_speed = root * root;
  out.coefficient = 0.125 * cd_speed * in.fluid_density * std::numbers::pi * d * d *
                    std::pow(eps, 2.0 - chi(out.reynolds));
  out.force = out.coefficient * in.relative_velocity;
  return out;
}

DragResult StokesDrag::evaluate(const DragInput& in) const {
  DragResult out;
  const double nu = in.fluid_viscosity / in.fluid_density;
  out.reynolds = in.fluid_fraction * norm(in.relative_velocity) * in.diameter / nu;
  out.coefficient = 3.0 * std::numbers::pi * in.fluid_viscosity * in.diameter * std::pow(in.fluid_fraction, 2.0 - 3.7);
  out.force = out.coefficient * in.relative_velocity;
  return out;
}

}  // namespace laden::coupling
