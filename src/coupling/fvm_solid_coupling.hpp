// DEM-FVM coupling on the Cartesian grid (paper, sections "Mesh-based model"
// and "Fluid-solid interaction"):
//   - eps per cell from the transfer grid (porosity_transfer_grid.hpp) for
//     the solids where they are now;
//   - at each sphere: eps_i of the cell that contains its centre, and u_f,i
//     of that cell (the paper) or trilinear (fvm.velocity_sampling);
//   - F_D from the drag law and F_int = F_D / eps_i - V_i rho_f g on the
//     solid (interaction_force.hpp, shared with the SPH side);
//   - the fluid's source of eq:fvm_momentum, f_int per cell = sum_i F_D,i / V_c
//     over the spheres whose centre is in the cell, split as
//     -f_int = S - K u with K_c = sum beta_i / V_c, S_c = sum beta_i v_i / V_c
//     (F_D = beta (u_f - v), the implicit part as OpenFOAM's forceSuSp).
// With the smoothed mapping (fvm.porosity.mapping = "smoothed",
// porosity_smoothed_kernel.hpp) one set of kernel weights per sphere gives
// eps_c, eps_i and u_f,i at the sphere, and the share of its F_D (and of K, S)
// each cell receives, instead of "the cell containing the centre".
#pragma once
#include <span>
#include <cstdint>
#include <memory>
#include <vector>

#include "drag_law.hpp"
#include "fvm_solver.hpp"
#include "interaction_force.hpp"
#include "particle_store.hpp"
#include "porosity_smoothed_kernel.hpp"
#include "porosity_transfer_grid.hpp"

namespace laden::coupling {

enum class PorosityMapping { transfer_grid, smoothed };

struct PorosityMappingSettings {
  PorosityMapping mapping = PorosityMapping::transfer_grid;
  int subcells_per_axis = 40;  // transfer grid
  Vec3 half_width;             // smoothed: kernel half-width per axis, m
  // smoothed: DEM-only planes (walls[].fluid = "none") normal to each axis, where the kernel folds
  std::array<std::vector<double>, 3> mirror_planes;
};

class FvmSolidCoupling {
 public:
  FvmSolidCoupling(const fvm::Grid& grid, const PorosityMappingSettings& porosity, fvm::VelocitySampling sampling,
                   std::unique_ptr<DragLaw> drag, double fluid_density, double fluid_viscosity);

  // eps per cell (compact) from the mapping for the owned solids.
  void update_fluid_fraction(const dem::ParticleStore& solids);
  const std::vector<double>& fluid_fraction() const { return fluid_fraction_; }
  void restore_fluid_fraction(std::vector<double> eps) { fluid_fraction_ = std::move(eps); }

  // eps_i (from fluid_fraction()) and u_f,i (from the fluid) at every owned
  // solid, then F_D and F_int with the gravity acting on the fluid now.
  void sample(const fvm::FvmSolver& fluid, const dem::ParticleStore& solids, const Vec3& gravity_now);
  const std::vector<FluidAtSolid>& samples() const { return samples_; }
  const std::vector<SolidInteraction>& interactions() const { return interactions_; }
  // The drag of each solid (by the index of the last sample()) replaced by
  // its mean over the DEM sub-steps (implicit drag): the cell source then
  // holds the solid velocity v with beta_i (u_f,i - v) equal to that mean.
  void replace_drag(std::span<const Vec3> drag);
  // coupling.pressure_force = "gradient": -V_i grad p(x_i) instead of
  // -V_i rho_f g, with grad p by the index of the last sample().
  void use_pressure_gradient(std::span<const Vec3> gradient, const dem::ParticleStore& solids);
  // coupling.lift / coupling.added_mass: further forces on each solid
  // (interaction_force.hpp: add_force), by the index of the last sample();
  // the cell source then carries minus their unscaled part, with the weights
  // of the drag.
  void add_forces(std::span<const Vec3> on_solid, std::span<const Vec3> unscaled);

  // -f_int of eq:fvm_momentum from the last sample(), per cell (compact).
  void momentum_source(std::vector<Vec3>& explicit_force_density, std::vector<double>& implicit_coefficient) const;
  // fvm.momentum_exchange = "drag_share" (fvm::FvmSettings::drag_share_source):
  // momentum_source() gives, per cell, the drag share the solids felt per
  // volume, S = -sum w s_i F_D,i / V_c (s_i = drag_share, 1 / eps_i), and
  // K' = sum w s_i beta_i / V_c; the solver scales both by eps_f on the faces.
  void set_drag_share_source(bool on) { drag_share_source_ = on; }
  // sum_i F_D,i of the last sample() (the fluid receives minus this).
  Vec3 total_drag() const;

  const DragLaw& drag() const { return *drag_; }
  const PorosityTransferGrid& transfer_grid() const { return transfer_; }
  PorosityMapping mapping() const { return mapping_; }
  double total_solid_volume() const;  // sum_c (1 - eps_c) V_c of the last update

 private:
  void drag_share_source(std::vector<Vec3>& S, std::vector<double>& K) const;
  fvm::Grid grid_;
  PorosityTransferGrid transfer_;
  PorosityMapping mapping_;
  std::unique_ptr<PorositySmoothedKernel> kernel_;
  fvm::VelocitySampling sampling_;
  std::unique_ptr<DragLaw> drag_;
  InteractionPhysics physics_;
  std::vector<double> fluid_fraction_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::vector<FluidAtSolid> samples_;
  std::vector<SolidInteraction> interactions_;
  std::vector<std::size_t> cell_of_solid_;  // cell containing each solid at the last sample()
  std::vector<double> coefficient_;         // beta_i of the last sample()
  std::vector<Vec3> solid_velocity_;        // v_i of the last sample()
  bool has_extra_forces_ = false;
  bool drag_share_source_ = false;           // add_forces() since the last sample()
  // u_f of the cells read by the last sample() (cell sampling): valid where
  // velocity_stamp_ equals sample_stamp_.
  std::vector<Vec3> interstitial_velocity_;
  std::vector<std::uint64_t> velocity_stamp_;
  std::uint64_t sample_stamp_ = 0;
  // The smoothed kernel's weights of each solid at the last sample(): solid
  // i's cells and weights are [weight_start_[i], weight_start_[i + 1]).
  std::vector<std::uint32_t> weight_start_, weight_cell_;
  std::vector<double> weight_value_;
};

}  // namespace laden::coupling
