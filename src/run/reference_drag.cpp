#include "reference_drag.hpp"

#include <cmath>
#include <numbers>

namespace laden::run {

ReferenceDrag::ReferenceDrag(std::string law) : law_(std::move(law)) {}

bool ReferenceDrag::known() const { return law_ == "di_felice" || law_ == "stokes"; }

double ReferenceDrag::force(double d, double eps, double speed, const FluidProperties& fluid) const {
  constexpr double pi = std::numbers::pi;
  if (law_ == "stokes") return 3.0 * pi * fluid.viscosity * d * speed * std::pow(eps, 2.0 - 3.7);
  if (law_ != "di_felice") return NAN;
  if (speed == 0.0) return 0.0;
  const double nu = fluid.viscosity / fluid.density;
  const double re = eps * speed * d / nu;
  const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
  const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(re), 2) / 2.0);
  return cd * fluid.density * pi * d * d * speed * speed * std::pow(eps, 2.0 - chi) / 8.0;
}

}  // namespace laden::run
