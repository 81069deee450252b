// The second stage of the packing before t = 0 (sph.packing.gravity_*): the
// packed fill relaxed under the run's own conditions.
//
// Why: the first stage (sph_packing.hpp) ends in a stable arrangement of the
// discrete equations under a uniform pressure, no gravity and a lid. That is
// not the equilibrium of the run: there the pressure rises with depth
// (gravity, hydrostatic densities set at the packed positions) and the top
// is a free surface, so the pair forces of eq:momentum-SPH between the
// particles differ layer by layer from those the packing balanced. Released,
// the fluid re-arranges towards the equilibrium of these equations: a slow
// creep of the particles near the walls and the free surface (0.64 mm/s rms
// 1.2 s after the start in the single-particle box, which moves a free 8 mm
// sphere by 1% against the force balance, docs/sph.md). Relaxing the packed
// fill under gravity, with the case's walls, hydrostatic densities and the
// free surface free (no lid), reaches that equilibrium before t = 0.
//
// The damping is light (sph.packing.gravity_damping_rate, 10/s by default):
// the creep is a slow mode of the particle arrangement, and a strong damping
// (the settling's 100/s, the first stage's 200/s) over-damps it, so it
// barely moves in the damped time and goes on once the fluid is free. Near
// the slow modes' own rate the damping takes them out in a few of its
// e-folding times. The stage acts only before t = 0: the run starts from its
// positions and densities at rest, and keeps the fluid free (or damped only
// by its own sph.settling).
#pragma once
#include <vector>

#include "domain.hpp"
#include "wcsph_solver.hpp"

namespace laden::run {

struct GravityRelaxationSettings {
  double duration = 0.0;       // s of fluid time; 0: no second stage
  double damping_rate = 10.0;  // velocity damping u *= 1/(1 + rate dt), 1/s
};

// The fluid relaxed under parameters (the case's gravity, its walls without
// a lid), in the order of fluid's ids, at rest: positions and densities
// moved, masses kept.
sph::FluidParticles relax_under_gravity(const sph::WcsphParameters& parameters, const sph::Kernel& kernel,
                                        const Domain& domain, const std::vector<sph::WallSurface>& walls,
                                        sph::FluidParticles fluid, const GravityRelaxationSettings& settings);

}  // namespace laden::run
