// Analytic references of the paper's three coupled cases, with the drag
// combined as the coupling combines it (F_int = F_D / eps - V rho_f g,
// interaction_force.hpp) but evaluated by the reference laws of
// reference_drag.hpp, not by the coupling's own DragLaw, so a wrong law
// cannot cancel out. Written against no fluid method: both sides use them.
//   terminal velocity (eq:vel_terminal_calc): (rho_s - rho_f) V |g| = |F_D(eps, v)| / eps
//   flow through a fixed block: sum_l n_l |F_D(eps_l, U / eps_l)| / eps_l = (M_f + rho_f V_s) |g|
//     (steady fluid momentum: gravity on the fluid plus the reaction of F_int)
//   settling block: m dv/dt = N (rho_s - rho_f) V |g| xi(t) - sum_l n_l |F_D(eps_l, v / eps_l)| / eps_l
//     (F_oob with u_f - v = -v / eps, gravity ramped by eq:f_g_damping)
//   pressure difference: dp = rho_f |g| dz + (|F_g| - |F_b|) / A
#pragma once
#include <vector>

#include "reference_drag.hpp"

namespace laden::run {

struct SphereLayer {
  double count = 0.0;          // spheres in the layer
  double fluid_fraction = 1.0; // eps_l
};

// |F_D| / eps for a relative speed (drag as the coupling applies it).
double drag_over_fraction(const ReferenceDrag& drag, double diameter, double fluid_fraction, double speed,
                          const FluidProperties& fluid);

double analytic_terminal_velocity(const ReferenceDrag& drag, double diameter, double solid_density,
                                  double fluid_fraction, const FluidProperties& fluid);

// Superficial velocity U through fixed layers of spheres that balances the force driving the fluid.
double analytic_block_flow_velocity(const ReferenceDrag& drag, double diameter,
                                    const std::vector<SphereLayer>& layers, double driving_force,
                                    const FluidProperties& fluid);

// Settling speed v of a block of layers once the drag balances its submerged weight.
double analytic_block_settling_velocity(const ReferenceDrag& drag, double diameter, double solid_density,
                                        const std::vector<SphereLayer>& layers, const FluidProperties& fluid);

// The settling curve v(t) after release, integrated (RK4) with the ramp of eq:t_damp.
struct SettlingCurve {
  std::vector<double> time, velocity, distance;
};
SettlingCurve integrate_block_settling(const ReferenceDrag& drag, double diameter, double solid_density,
                                       const std::vector<SphereLayer>& layers, const FluidProperties& fluid,
                                       double t_damp, double duration, double dt);

}  // namespace laden::run
