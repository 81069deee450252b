// Kernel interpolation of the fluid at arbitrary points (Shepard-normalised):
//   f(x) = sum_a f_a V_a W(x - x_a) / sum_a V_a W(x - x_a)
// the form the paper uses for eps_i and u_f,i at a solid particle (the
// equation after eq:DiFelice). Used by the case analyses (profiles) and, later,
// by the coupling.
#pragma once
#include <span>
#include <vector>

#include "cell_list.hpp"
#include "fluid_particles.hpp"
#include "kernel.hpp"

namespace laden::sph {

struct FluidSample {
  double weight = 0.0;  // sum_a V_a W: 0 when no fluid particle is in reach
  double fluid_fraction = 1.0;
  Vec3 velocity;
  double pressure = 0.0;
  double density = 0.0;  // superficial
};

class FluidSampler {
 public:
  FluidSampler(const Kernel& kernel, const Domain& domain, const FluidParticles& particles);
  FluidSample at(const Vec3& x) const;

 private:
  Kernel kernel_;
  const FluidParticles& particles_;
  CellList cells_;
};

}  // namespace laden::sph
