// Contact sub-models of the paper's DEM (section "Governing equations of the
// solid phase", after eq:ContactSum): a linear spring-dashpot in the normal
// direction and a linear spring limited by the Coulomb condition in the
// tangential direction (Markauskas et al. 2015; Kruggel-Emden et al. 2014).
// Normal, damping and tangential parts are independent and composed by
// evaluate_contact(), the small inlinable per-pair function the loops call.
//
// Conventions: for the pair (i, j), n points from j to i, the overlap is
// R_i + R_j - |x_i - x_j| > 0, the force returned acts on i (j receives its
// opposite), and the torque on each partner is -R (n x F_t).
#pragma once
#include <cmath>
#include <numbers>

#include "vec3.hpp"

namespace laden::dem {

// Normal elastic part: Hooke spring F_n = k_n delta.
struct LinearSpringNormal {
  double kn = 0.0;  // N/m
  double force(double overlap) const { return kn * overlap; }
  double stiffness() const { return kn; }
};

// Normal dissipation, F_d = -c v_n. Each model also relates the undamped
// frequency omega0 = sqrt(k/m_eff) of a contact to its damped frequency, which
// fixes the contact time t_c = pi / omega_damped.
struct NoDamping {
  double coefficient(double /*kn*/, double /*m_eff*/) const { return 0.0; }
  double damped_frequency(double omega0) const { return omega0; }
  double undamped_frequency(double omega) const { return omega; }
};

// c = m_eff gamma_n: LAMMPS gran/hooke convention, gamma_n in 1/s.
struct ViscousDamping {
  double gamma_n = 0.0;
  double coefficient(double /*kn*/, double m_eff) const { return m_eff * gamma_n; }
  double damped_frequency(double omega0) const {
    const double beta = 0.5 * gamma_n;
    return omega0 > beta ? std::sqrt(omega0 * omega0 - beta * beta) : 0.0;  // 0: overdamped
  }
  double undamped_frequency(double omega) const { return std::sqrt(omega * omega + 0.25 * gamma_n * gamma_n); }
};

// c = 2 zeta sqrt(k_n m_eff) with zeta = -ln e / sqrt(pi^2 + ln^2 e): every
// contact, whatever its masses, has the restitution coefficient e.
struct RestitutionDamping {
  double restitution = 1.0;
  double two_zeta = 0.0;
  explicit RestitutionDamping(double e = 1.0) : restitution(e) {
    const double l = std::log(e);
    two_zeta = -2.0 * l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
  }
  double zeta() const { return 0.5 * two_zeta; }
  double coefficient(double kn, double m_eff) const { return two_zeta * std::sqrt(kn * m_eff); }
  double damped_frequency(double omega0) const { return omega0 * std::sqrt(1.0 - zeta() * zeta()); }
  double undamped_frequency(double omega) const { return omega / std::sqrt(1.0 - zeta() * zeta()); }
};

// No tangential force, no history.
struct Frictionless {
  static constexpr bool has_history = false;
  Vec3 force(const Vec3&, const Vec3&, double, double, double, double, Vec3&) const { return {}; }
};

// Linear tangential spring on the stored tangential displacement, with
// tangential damping, limited by the Coulomb condition |F_t| <= mu |F_n|.
struct LinearCoulombTangential {
  static constexpr bool has_history = true;
  double kt = 0.0;             // N/m
  double damping_ratio = 0.5;  // c_t / c_n

  // n: contact normal; vt: tangential slip velocity at the contact point;
  // cn: normal damping coefficient; fn: normal force magnitude (signed);
  // history: tangential displacement, updated in place.
  [[gnu::always_inline]] Vec3 force(const Vec3& n, const Vec3& vt, double cn, double fn, double mu, double dt,
                                    Vec3& history) const {
    // Rotate the stored displacement onto the current contact plane, keeping its length.
    const double hn = dot(history, n);
    if (hn != 0.0) {
      const double before = norm2(history);
      history -= hn * n;
      // Rescale unless the length changed below round-off (a steady contact).
      if (hn * hn > 1e-15 * before) {
        const double after = norm2(history);
        if (after > 0.0) history *= std::sqrt(before / after);
      }
    }
    history += vt * dt;
    const double ct = damping_ratio * cn;
    Vec3 ft = -kt * history - ct * vt;
    const double limit = mu * std::fabs(fn);
    const double ft2 = norm2(ft);
    if (ft2 > limit * limit) {  // sliding: cap at the Coulomb limit, keep the spring consistent
      ft *= limit / std::sqrt(ft2);
      if (kt > 0.0) history = -(ft + ct * vt) / kt;
    }
    return ft;
  }
};

// One contact. relative_velocity = v_i - v_j (centres); spin = R_i w_i + R_j w_j;
// cn: normal damping coefficient of this pair (Damping::coefficient, fixed per
// pair, so the loops compute it once per neighbour-list build); mu: Coulomb
// coefficient. Writes the force on i and n x F_t (the torque on a partner of
// radius R is -R n x F_t) straight into their destinations, and returns the
// signed normal force.
template <class Normal, class Tangential>
[[gnu::always_inline]] inline double evaluate_contact(const Normal& normal, const Tangential& tangential,
                                                      const Vec3& n, double overlap, const Vec3& relative_velocity,
                                                      const Vec3& spin, double cn, double mu, double dt,
                                                      Vec3& history, Vec3& force, Vec3& n_cross_ft) {
  const double vn = dot(relative_velocity, n);
  const double fn = normal.force(overlap) - cn * vn;
  if constexpr (Tangential::has_history) {
    const Vec3 vt = relative_velocity - vn * n - cross(spin, n);
    const Vec3 ft = tangential.force(n, vt, cn, fn, mu, dt, history);
    force = fn * n + ft;
    n_cross_ft = cross(n, ft);
  } else {
    force = fn * n;
    n_cross_ft = Vec3{};
  }
  return fn;
}

}  // namespace laden::dem
