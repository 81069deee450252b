// Slab averages of an SPH fluid for the coupled case analyses and the monitors: the fluid
// particles with |x_axis - level| < thickness / 2 (minimum image on a
// periodic axis).
#pragma once
#include "domain.hpp"
#include "fluid_particles.hpp"

namespace laden::run {

// Volume-weighted mean velocity sum V_a u_a / sum V_a; zero for an empty slab.
Vec3 slab_mean_velocity(const sph::FluidParticles& fluid, const Domain& domain, int axis, double level,
                        double thickness);
// Volume-weighted mean fluid fraction sum V_a eps_a / sum V_a; NaN for an empty slab.
double slab_mean_fluid_fraction(const sph::FluidParticles& fluid, const Domain& domain, int axis, double level,
                                double thickness);
// Mean pressure; NaN for an empty slab.
double slab_mean_pressure(const sph::FluidParticles& fluid, const Domain& domain, int axis, double level,
                          double thickness);
// sum_a m_a / rho_bar_a.
double fluid_volume_of(const sph::FluidParticles& fluid);

}  // namespace laden::run
