// Tait equation of state in the locally averaged form, the paper's eq:state:
//   p = rho0 c^2 / gamma [ (rho_bar / (eps rho0))^gamma - 1 ] + B
// rho_bar is the superficial density, eps the fluid fraction, B the
// background pressure (0 for a free surface, > 0 against tensile instability).
#pragma once
#include <cmath>

namespace laden::sph {

struct TaitEquationOfState {
  double reference_density = 1000.0;  // rho0
  double sound_speed = 10.0;          // c
  double gamma = 7.0;
  double background_pressure = 0.0;   // B

  double stiffness() const { return reference_density * sound_speed * sound_speed / gamma; }

  double pressure(double superficial_density, double fluid_fraction) const {
    const double ratio = superficial_density / (fluid_fraction * reference_density);
    return stiffness() * (integer_power(ratio) - 1.0) + background_pressure;
  }
  // Inverse: the physical density (rho_bar / eps) at which the pressure is p.
  double density_at(double p) const {
    return reference_density * std::pow((p - background_pressure) / stiffness() + 1.0, 1.0 / gamma);
  }

 private:
  // ratio^gamma; gamma = 7 (the paper's value) without std::pow.
  double integer_power(double ratio) const {
    if (gamma == 7.0) {
      const double r2 = ratio * ratio;
      return r2 * r2 * r2 * ratio;
    }
    return std::pow(ratio, gamma);
  }
};

}  // namespace laden::sph
