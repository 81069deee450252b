#include "interaction_force.hpp"

namespace laden::coupling {

SolidInteraction interaction_force(const DragLaw& drag, const FluidAtSolid& fluid, const Vec3& solid_velocity,
                                   double diameter, double volume, const InteractionPhysics& physics) {
  SolidInteraction out;
  if (!fluid.in_fluid) return out;
  DragInput in;
  in.relative_velocity = fluid.fluid_velocity - solid_velocity;
  in.diameter = diameter;
  in.fluid_fraction = fluid.fluid_fraction;
  in.fluid_density = physics.fluid_density;
  in.fluid_viscosity = physics.fluid_viscosity;
  const DragResult d = drag.evaluate(in);
  out.drag = d.force;
  out.reynolds = d.reynolds;
  out.interaction = d.force / fluid.fluid_fraction - volume * physics.fluid_density * physics.gravity;
  return out;
}

void interaction_forces(const DragLaw& drag, const dem::ParticleStore& solids, std::span<const FluidAtSolid> fluid,
                        const InteractionPhysics& physics, std::vector<SolidInteraction>& out) {
  const auto n = static_cast<std::ptrdiff_t>(solids.owned());
  out.resize(solids.owned());
#pragma omp parallel for schedule(static) if (n > 512)
  for (std::ptrdiff_t i = 0; i < n; ++i)
    out[i] = interaction_force(drag, fluid[i], solids.velocity[i], 2.0 * solids.radius[i], solids.volume[i], physics);
}

}  // namespace laden::coupling
