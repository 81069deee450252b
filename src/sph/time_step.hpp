// Variable time step of weakly compressible SPH (Monaghan 1992; Morris et al. 1997):
//   CFL        dt_c = C_cfl h / (c + max|u|)
//   viscous    dt_v = C_visc h^2 / nu
//   force      dt_f = C_force sqrt(h / max|a|)
// and an optional upper bound. The smallest is taken.
#pragma once
#include <limits>

namespace laden::sph {

struct TimeStepRule {
  double cfl = 0.25;
  double viscous = 0.125;
  double force = 0.25;
  double maximum = std::numeric_limits<double>::infinity();

  double step(double h, double sound_speed, double max_speed, double kinematic_viscosity,
              double max_acceleration) const;
};

}  // namespace laden::sph
