// Di Felice (1994) drag on a sphere in a suspension, as used by the paper:
//   eq:DiFelice          F_D = 1/8 C_d rho_f pi d^2 (u_f - v) |u_f - v| eps^(2 - chi)
//   eq:DiFelice_DragCoef C_d = (0.63 + 4.8 / sqrt(Re))^2
//   eq:DeFelice_ksi      chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2 / 2)
// with Re = eps |u_f - v| d / nu. The product C_d |u_f - v| is evaluated as
// (0.63 sqrt|u_r| + 4.8 sqrt(nu / (eps d)))^2, which is finite at Re -> 0
// (where chi -> 3.7), so a particle at rest in still fluid needs no special case.
#pragma once
#include "drag_law.hpp"

namespace laden::coupling {

class DiFeliceDrag final : public DragLaw {
 public:
  std::string name() const override { return "di_felice"; }
  DragResult evaluate(const DragInput& input) const override;
  static double drag_coefficient(double reynolds);  // eq:DiFelice_DragCoef
  static double chi(double reynolds);               // eq:DeFelice_ksi
};

// Stokes drag 3 pi mu d (u_f - v) with the same eps^(2 - chi) factor at
// chi = 3.7 (Di Felice's creeping-flow limit); for tests and slow flows.
class StokesDrag final : public DragLaw {
 public:
  std::string name() const override { return "stokes"; }
  DragResult evaluate(const DragInput& input) const override;
};

}  // namespace laden::coupling
