// Evaluates the rates of every fluid particle: pressure from eq:state, then
// D rho/Dt and D u/Dt from the fluid pairs (pair_terms.hpp), the wall ghosts
// (ghost_lattice.hpp), the body force and the external force per particle.
// For each particle the loop gathers the partners inside the support into a
// batch (no branch per pair), then evaluates the kernel factors and the pair
// terms a pack of pairs at a time and adds them to both particles
// (pair_lanes.hpp).
// Threads split the half pair list into blocks of equal pair count; each
// thread accumulates into its own buffer and the buffers are added in thread
// order, so results are deterministic for a given thread count. The loop
// runs in the pair list's cell order (fluid_pair_list.hpp): the inputs are
// copied into it and the rates copied back to the particles' own order.
#pragma once
#include <vector>

#include "domain.hpp"
#include "equation_of_state.hpp"
#include "fluid_pair_list.hpp"
#include "fluid_particles.hpp"
#include "ghost_lattice.hpp"
#include "kernel.hpp"
#include "pair_loop_context.hpp"
#include "pair_terms.hpp"

namespace laden::sph {

struct RateParameters {
  TaitEquationOfState eos;
  double kinematic_viscosity = 1e-6;
  double delta_ratio = 0.1;  // delta / h, eq:momentum-SPH
  Vec3 gravity;
  double wall_min_distance = 0.0;  // floor of d_a in the ghost velocity factor, m
  bool wall_pressure_floor = true;  // "adami": wall particles never in tension, p_w >= 0 (wall_pressure_extrapolation.hpp)
  double density_diffusion = 0.0;  // delta of delta-SPH (pair_terms.hpp); 0: off
  double artificial_viscosity = 0.0;  // alpha of Monaghan's artificial viscosity (pair_terms.hpp); 0: off
  bool tangential_pressure_gradient = true;  // ghost pressure follows the fluid's gradient along the wall
  // SIMD lanes of the pair loop (pair_lanes.hpp): 2, 4 or 8, a build the
  // processor runs (case.simd, core/simd_choice.hpp); 4 is "portable".
  int lanes = 4;
};

// The constants of delta-SPH and of the artificial viscosity (pair_terms.hpp)
// for smoothing length h: the fluid pair loop and the wall particles' pass
// (adami_walls.cpp) use the same ones.
DensityDiffusion density_diffusion_terms(const RateParameters& parameters, const Domain& domain, double h);
ArtificialViscosity artificial_viscosity_terms(const RateParameters& parameters, double h);

class RateEvaluator {
 public:
  // Throws std::invalid_argument when parameters.lanes is not a build this
  // processor runs (the case's case.simd is checked before, as an InputError).
  RateEvaluator(const Kernel& kernel, const Domain& domain, RateParameters parameters);

  void evaluate(FluidParticles& particles, const FluidPairList& list, const std::vector<WallSurface>& walls,
                const GhostLattice& lattice);
  const RateParameters& parameters() const { return parameters_; }
  // The wall-gradient sums of the last evaluation: row q belongs to the
  // list's wall_particles()[q]; empty without tangential_pressure_gradient.
  const std::vector<GradientSums>& wall_gradient_sums() const { return thread_gradients_[0]; }
  const Kernel& kernel() const { return kernel_; }

 private:
  // One thread's partners of the current particle that lie inside the support.
  struct PairBatch {
    std::vector<std::uint32_t> partner;
    std::vector<double> dx, dy, dz, r2;
    void resize(std::size_t size);
  };

  template <bool with_diffusion, bool with_gradient, class K>
  void pair_loop(const K& kernel, const FluidPairList& list, std::size_t n);
  void wall_loop(FluidParticles& particles, const FluidPairList& list, const std::vector<WallSurface>& walls,
                 const GhostLattice& lattice);

  Kernel kernel_;
  Domain domain_;
  RateParameters parameters_;
  std::vector<PairInput> inputs_;
  std::vector<std::vector<PairRate>> thread_rates_;  // [0] is the result
  std::vector<std::size_t> thread_start_;
  std::vector<std::int32_t> wall_index_;  // by sorted index: index among the wall particles, or -1
  std::vector<std::uint8_t> near_wall_;   // a or a listed partner has a wall index
  std::uint64_t near_wall_version_ = 0;   // the list version near_wall_ was made for
  std::vector<std::vector<GradientSums>> thread_gradients_;  // [0] is the result
  std::vector<PairBatch> thread_batches_;
};

}  // namespace laden::sph
