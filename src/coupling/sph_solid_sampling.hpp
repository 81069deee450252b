// The fluid at each solid by normalised kernel interpolation over the fluid
// particles (the equation after eq:DiFelice):
//   eps_i   = sum_a eps_a V_a W_ai / sum_a V_a W_ai
//   u_f,i   = sum_a u_a   V_a W_ai / sum_a V_a W_ai
// with V_a = m_a / rho_bar_a. The denominator S_i = sum_a V_a W_ai is kept:
// eq:f_int_S-F distributes F_int with the same weights. A solid with no fluid
// particle in reach (above a free surface) has weight 0.
#pragma once
#include <span>
#include <vector>

#include "domain.hpp"
#include "fluid_particles.hpp"
#include "kernel.hpp"
#include "sph_solid_pairs.hpp"

namespace laden::coupling {

struct SolidSample {
  double weight = 0.0;          // S_i = sum_a V_a W_ai
  double fluid_fraction = 1.0;  // eps_i
  Vec3 fluid_velocity;          // u_f,i
};

// eps: the fluid fraction of each fluid particle from the solids (used
// whatever the coupling mode; in one-way mode the fluid itself keeps eps = 1).
// pair_weights (optional): V_a W_ai of every pair in the solid-major order of
// the list (0 outside the support), for the distribution of the same step.
// lanes: the build of the W_ai loop (fluid_solid_lanes.hpp), 2, 4 or 8.
void sample_fluid_at_solids(const sph::Kernel& kernel, int lanes, const Domain& domain,
                            const sph::FluidParticles& fluid,
                            std::span<const double> eps, std::span<const Vec3> solids, const FluidSolidPairs& pairs,
                            std::vector<SolidSample>& samples, std::vector<double>* pair_weights = nullptr);

}  // namespace laden::coupling
