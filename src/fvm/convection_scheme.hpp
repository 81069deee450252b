// Bounded (TVD) interpolation of the convected velocity to the faces of the
// staggered momentum control volumes, for the convective term of
// eq:fvm_momentum, div(eps rho u (x) u). A face value is
//   phi_f = phi_C + 0.5 * limiter(r) * (phi_D - phi_C),  r = (phi_C - phi_U) / (phi_D - phi_C)
// with C the upwind, D the downwind and U the far-upwind value (Sweby form,
// written without the division). van Leer and minmod are second order on
// smooth fields and bounded; upwind is first order; central is unbounded and
// for tests only.
#pragma once
#include <algorithm>
#include <string>
#include <vector>

namespace laden::fvm {

enum class ConvectionScheme { upwind, minmod, van_leer, central };

ConvectionScheme convection_scheme_from_name(const std::string& name);  // InputError if unknown
std::vector<std::string> convection_scheme_names();

// Value at the face between C and D, for a flux going from C to D.
inline double limited_face_value(ConvectionScheme scheme, double upwind_far, double upwind,
                                 double downwind) {
  const double a = upwind - upwind_far;  // upstream slope
  const double b = downwind - upwind;    // downstream slope
  switch (scheme) {
    case ConvectionScheme::upwind: return upwind;
    case ConvectionScheme::central: return upwind + 0.5 * b;
    case ConvectionScheme::minmod:
      if (a * b <= 0.0) return upwind;
      return upwind + 0.5 * (a > 0.0 ? std::min(a, b) : std::max(a, b));
    case ConvectionScheme::van_leer:
      if (a * b <= 0.0) return upwind;
      return upwind + a * b / (a + b);
  }
  return upwind;
}

// Face value for a flux F between the values ... m1 = phi_{k-1}, p0 = phi_k,
// p1 = phi_{k+1}, p2 = phi_{k+2}, the face lying between k and k+1.
inline double convected_value(ConvectionScheme scheme, double flux, double m1, double p0, double p1,
                              double p2) {
  return flux >= 0.0 ? limited_face_value(scheme, m1, p0, p1) : limited_face_value(scheme, p2, p1, p0);
}

}  // namespace laden::fvm
