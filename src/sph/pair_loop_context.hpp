// What one thread of the fluid pair loop works on (rate_evaluator.cpp sets it
// up, pair_lanes_body.hpp runs it): the half pair list, the packed particle
// inputs, the loop constants, the thread's rate and wall-gradient buffers and
// its scratch batch. Plain pointers and values, so the loop keeps them in
// registers and cannot suspect its stores of changing them.
#pragma once
#include <cstddef>
#include <cstdint>

#include "pair_terms.hpp"

namespace laden::sph {

// Sums of the renormalised pressure gradient at a wall particle (Randles &
// Libersky): G = sum V_b (p_b - p_a) grad_a W, M = sum V_b (r_b - r_a) (x) grad_a W,
// M as its upper triangle xx xy xz yy yz zz.
struct GradientSums {
  double G[3];
  double M[6];
};

struct PairLoopContext {
  // The half list in CSR form and the particles' inputs.
  const std::uint32_t* start = nullptr;
  const std::uint32_t* partner = nullptr;
  const PairInput* in = nullptr;
  // Constants.
  double support2 = 0.0;  // (kernel support)^2
  double nu = 0.0;        // kinematic viscosity
  double delta2 = 0.0;    // (0.1 h)^2 of eq:momentum-SPH
  double r_floor = 0.0;   // below it 1/r is unused (the kernels' inner piece)
  bool any_periodic = false;
  bool periodic[3] = {false, false, false};
  double length[3] = {0.0, 0.0, 0.0};
  DensityDiffusion diffusion;
  ArtificialViscosity artificial;
  // The wall-gradient sums: wall_index[a] is a's row in gradients, or -1;
  // near_wall[a] is 1 when a or one of its listed partners has a row.
  const std::int32_t* wall_index = nullptr;
  const std::uint8_t* near_wall = nullptr;
  GradientSums* gradients = nullptr;
  // This thread's rate buffer (every particle) and scratch batch, sized for
  // the most partners of one particle plus one pack.
  PairRate* rates = nullptr;
  std::uint32_t* batch_partner = nullptr;
  double* batch_dx = nullptr;
  double* batch_dy = nullptr;
  double* batch_dz = nullptr;
  double* batch_r2 = nullptr;
};

}  // namespace laden::sph
