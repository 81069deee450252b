// The fluid-solid interaction force on each solid (section "Fluid-solid
// interaction"): drag F_D from the chosen law (coupling.drag, drag_law.hpp,
// e.g. eq:DiFelice) at the interpolated eps_i and u_f,i, combined with the
// pressure-gradient force as Oschmann et al. (2014) do,
//   F_int = F_D / eps_i - V_i rho_f g,
// which enters eq:sp_newton and, with the opposite sign, the fluid
// (eq:f_int_S-F). g is the gravity acting on the fluid at the time. Shared by
// both fluid methods: only the samples differ.
#pragma once
#include <span>
#include <vector>

#include "drag_law.hpp"
#include "particle_store.hpp"

namespace laden::coupling {

struct FluidAtSolid {
  bool in_fluid = true;         // false: no fluid in reach, no force
  double fluid_fraction = 1.0;  // eps_i
  Vec3 fluid_velocity;          // u_f,i
};

struct InteractionPhysics {
  double fluid_density = 1000.0;  // rho_f
  double fluid_viscosity = 1e-3;  // mu, Pa s
  Vec3 gravity;                   // acting on the fluid now
};

struct SolidInteraction {
  Vec3 drag;         // F_D
  Vec3 interaction;  // F_int
  double reynolds = 0.0;
};

SolidInteraction interaction_force(const DragLaw& drag, const FluidAtSolid& fluid, const Vec3& solid_velocity,
                                   double diameter, double volume, const InteractionPhysics& physics);

// Every owned solid of the store.
void interaction_forces(const DragLaw& drag, const dem::ParticleStore& solids, std::span<const FluidAtSolid> fluid,
                        const InteractionPhysics& physics, std::vector<SolidInteraction>& out);

}  // namespace laden::coupling
