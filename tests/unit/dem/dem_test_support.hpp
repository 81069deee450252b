// Small builders shared by the DEM unit and validation tests.
#pragma once
#include <memory>
#include <string>

#include "dem_solver.hpp"

namespace laden::dem::testing {

// Axis-aligned box; walls on the faces listed in "walls" (e.g. "zlo zhi"), with
// optional friction; periodic axes given as "xy".
inline Domain box(Vec3 lo, Vec3 hi, const std::string& walls = "", const std::string& periodic = "",
                  std::optional<double> friction = std::nullopt) {
  Domain d;
  d.lo = lo;
  d.hi = hi;
  for (char c : periodic) d.periodic[c - 'x'] = true;
  const char* names[6] = {"xlo", "xhi", "ylo", "yhi", "zlo", "zhi"};
  for (int f = 0; f < 6; ++f) {
    if (walls.find(names[f]) == std::string::npos) continue;
    WallPlane w;
    w.name = names[f];
    const int axis = f / 2;
    w.point = (f % 2 == 0) ? lo : hi;
    w.normal[axis] = (f % 2 == 0) ? 1.0 : -1.0;
    w.friction = friction;
    d.walls.push_back(w);
  }
  return d;
}

inline ContactModel linear_model(double kn, const std::string& damping, double e_or_gamma,
                                 const std::string& tangential, double reference_mass) {
  ContactInputs in;
  in.kn = kn;
  in.restitution = damping == "restitution" ? e_or_gamma : 0.5;
  in.gamma_n = damping == "viscous" ? e_or_gamma : 0.0;
  in.reference_mass = reference_mass;
  return make_contact_model("linear", damping, tangential, in);
}

inline SphereSpec sphere(Vec3 x, Vec3 v, double radius, double density) {
  SphereSpec s;
  s.position = x;
  s.velocity = v;
  s.radius = radius;
  s.density = density;
  return s;
}

inline SolverSettings settings(double dt, Vec3 gravity = {}, double skin = 0.0) {
  SolverSettings s;
  s.time_step = dt;
  s.gravity = gravity;
  s.skin = skin;
  return s;
}

inline std::size_t index_of(const DemSolver& solver, std::int64_t id) { return solver.particles().index_of(id); }

}  // namespace laden::dem::testing
