// Particle packing before t = 0 (sph.packing.*): the start lattice relaxed
// into a stable arrangement of the discrete equations.
//
// Why: under a positive pressure the symmetric pressure term of
// eq:momentum-SPH, -sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad W_ab, acts on
// the particle positions like the pair potential 2 p V_a V_b W(r_ab). For
// Wendland C2 at h = 1.5 dx the simple cubic lattice is a saddle of that
// potential: its long transverse waves (columns sliding past each other) have
// a negative stiffness, -0.4% of the longitudinal one (docs/sph.md, worked
// out on the lattice; the face-centred and body-centred cubic lattices are
// saddles too). A transverse mode leaves the densities unchanged, so the
// equation of state does not hold it; water at rest started on the lattice
// drifts into sliding columns seeded by the walls and the free surface.
//
// The packing (as PySPH's packing and Colagrossi et al. 2012 relax a start
// distribution under a uniform pressure): the lattice is jittered by a
// deterministic pseudo-random offset (`sph.packing.jitter` dx) to leave the
// saddle, then the fluid solver itself runs `sph.packing.steps` steps with
// the case's walls, a lid at the free surface, no gravity, the uniform
// background pressure `sph.packing.pressure` (in units of rho0 c^2) and
// velocities damped at `sph.packing.damping_rate`. The particles end in a
// local minimum of the potential, a stable arrangement; the caller then sets
// the densities (hydrostatic or uniform) at the packed positions and the
// case starts at rest from there, or from the second stage's relaxation
// under gravity (sph_gravity_relaxation.hpp, sph.packing.gravity_duration).
#pragma once
#include <cstdint>
#include <vector>

#include "domain.hpp"
#include "lattice.hpp"
#include "wcsph_solver.hpp"

namespace laden::run {

struct PackingSettings {
  std::int64_t steps = 0;      // 0: no packing, the lattice as generated
  double jitter = 0.05;        // amplitude of the start offset, in units of dx
  double pressure = 0.3;       // uniform background pressure, in units of rho0 c^2
  double damping_rate = 200.0; // velocity damping u *= 1/(1 + rate dt), 1/s
};

struct PackingInput {
  sph::WcsphParameters parameters;  // the case's; gravity and background pressure are replaced
  const sph::Kernel* kernel = nullptr;
  std::vector<sph::WallSurface> walls;  // the case's walls, plus a lid at a free surface
  std::vector<sph::LatticePoint> points;
  double spacing = 0.0;            // dx
  double reference_density = 0.0;  // rho0
};

// A lid for the packing: a free-slip plane at the free surface (top, along
// up), unless a wall already lies there.
void add_packing_lid(std::vector<sph::WallSurface>& walls, const Vec3& up, double top);

// The packed positions, in the order of input.points.
std::vector<Vec3> pack_lattice(const PackingInput& input, const Domain& domain, const PackingSettings& settings);

}  // namespace laden::run
