// The drag laws again, for the analytic references only (sph_dem_analytic.hpp):
// written a second time from the source equations, in their published form,
// without the coupling's DragLaw classes, so a wrong law in the simulation
// cannot cancel out of a comparison with its own "analytic" answer.
//   di_felice  F = (1/8) C_d rho_f pi d^2 |u_r|^2 eps^(2 - chi)   (eq:DiFelice)
//              C_d = (0.63 + 4.8 / sqrt(Re))^2                  (eq:DiFelice_DragCoef)
//              chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)     (eq:DeFelice_ksi)
//              Re = eps |u_r| d / nu
//   stokes     F = 3 pi mu d |u_r| eps^(2 - 3.7)                 (Di Felice's creeping-flow factor)
// A law with no reference here gives NaN references (the summary then says so).
#pragma once
#include <string>

namespace laden::run {

struct FluidProperties {
  double density = 1000.0;   // rho_f
  double viscosity = 1e-3;   // mu, Pa s
  double gravity = 9.81;     // |g|
};

class ReferenceDrag {
 public:
  explicit ReferenceDrag(std::string law);
  const std::string& law() const { return law_; }
  bool known() const;
  // |F_D| on a sphere of diameter d at fluid fraction eps and relative speed |u_r|.
  double force(double diameter, double fluid_fraction, double speed, const FluidProperties& fluid) const;

 private:
  std::string law_;
};

}  // namespace laden::run
