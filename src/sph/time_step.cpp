#include "time_step.hpp"

#include <algorithm>
#include <cmath>

namespace laden::sph {

double TimeStepRule::step(double h, double sound_speed, double max_speed, double nu, double max_acceleration) const {
  double dt = maximum;
  dt = std::min(dt, cfl * h / (sound_speed + max_speed));
  if (nu > 0.0) dt = std::min(dt, viscous * h * h / nu);
  if (max_acceleration > 0.0) dt = std::min(dt, force * std::sqrt(h / max_acceleration));
  return dt;
}

}  // namespace laden::sph
