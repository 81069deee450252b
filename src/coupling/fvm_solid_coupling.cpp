#include "fvm_solid_coupling.hpp"

namespace laden::coupling {

namespace {

// Interstitial velocity of a cell consistent with its mass fluxes: per axis,
// the mean of the superficial face velocities eps_f u_f divided by eps_c (on
// the staggered grid the plain face average would give a sphere in a cell
// next to an eps jump a velocity that is not its flux through the cell over eps_c).
Vec3 cell_interstitial_velocity(const fvm::FvmSolver& fluid, const std::array<int, 3>& c) {
  Vec3 u;
  const double eps_c = fluid.fluid_fraction(c[0], c[1], c[2]);
  for (int a = 0; a < 3; ++a) {
    std::array<int, 3> lo = c, hi = c;
    lo[a] -= 1, hi[a] += 1;
    const double eps_lo = 0.5 * (eps_c + fluid.fluid_fraction(lo[0], lo[1], lo[2]));
    const double eps_hi = 0.5 * (eps_c + fluid.fluid_fraction(hi[0], hi[1], hi[2]));
    const double u_lo = fluid.face_velocity(a, c[0], c[1], c[2]);
    const double u_hi = fluid.face_velocity(a, c[0] + (a == 0), c[1] + (a == 1), c[2] + (a == 2));
    u[a] = 0.5 * (eps_lo * u_lo + eps_hi * u_hi) / eps_c;
  }
  return u;
}

std::array<int, 3> cell_index(const fvm::Grid& grid, std::size_t cell) {
  const std::size_t nx = grid.n(0), ny = grid.n(1);
  return {int(cell % nx), int((cell / nx) % ny), int(cell / (nx * ny))};
}

}  // namespace

FvmSolidCoupling::FvmSolidCoupling(const fvm::Grid& grid, const PorosityMappingSettings& porosity,
                                   fvm::VelocitySampling sampling, std::unique_ptr<DragLaw> drag, double fluid_density,
                                   double fluid_viscosity)
    : grid_(grid),
      transfer_(grid.lo(), grid.hi(), grid.cells(), {grid.periodic(0), grid.periodic(1), grid.periodic(2)},
                porosity.subcells_per_axis),
      mapping_(porosity.mapping),
      sampling_(sampling),
      drag_(std::move(drag)),
      fluid_fraction_(grid.cell_count(), 1.0) {
  physics_.fluid_density = fluid_density;
  physics_.fluid_viscosity = fluid_viscosity;
  if (mapping_ == PorosityMapping::smoothed)
    kernel_ = std::make_unique<PorositySmoothedKernel>(grid.lo(), grid.hi(), grid.cells(),
                                                       std::array<bool, 3>{grid.periodic(0), grid.periodic(1),
                                                                           grid.periodic(2)},
                                                       porosity.half_width, porosity.mirror_planes);
}

double FvmSolidCoupling::total_solid_volume() const {
  double sum = 0.0;
  for (double eps : fluid_fraction_) sum += 1.0 - eps;
  return sum * grid_.cell_volume();
}

void FvmSolidCoupling::update_fluid_fraction(const dem::ParticleStore& solids) {
  const std::size_t n = solids.owned();
  centres_.assign(solids.position.begin(), solids.position.begin() + n);
  radii_.assign(solids.radius.begin(), solids.radius.begin() + n);
  if (kernel_) kernel_->compute(centres_, radii_, fluid_fraction_);
  else transfer_.compute(centres_, radii_, fluid_fraction_);
}

void FvmSolidCoupling::sample(const fvm::FvmSolver& fluid, const dem::ParticleStore& solids, const Vec3& gravity_now) {
  const std::size_t n = solids.owned();
  physics_.gravity = gravity_now;
  samples_.resize(n);
  interactions_.resize(n);
  cell_of_solid_.resize(n);
  coefficient_.resize(n);
  solid_velocity_.assign(solids.velocity.begin(), solids.velocity.begin() + n);
  has_extra_forces_ = false;
  // u_f of a cell once per sample, when a sphere first reads it (many spheres
  // read one cell; a large grid with few spheres computes only their cells).
  velocity_stamp_.resize(grid_.cell_count(), 0);
  interstitial_velocity_.resize(grid_.cell_count());
  ++sample_stamp_;
  const auto cell_velocity = [&](std::size_t cell) -> const Vec3& {
    if (velocity_stamp_[cell] != sample_stamp_) {
      interstitial_velocity_[cell] = cell_interstitial_velocity(fluid, cell_index(grid_, cell));
      velocity_stamp_[cell] = sample_stamp_;
    }
    return interstitial_velocity_[cell];
  };
  weight_start_.assign(1, 0);
  weight_cell_.clear();
  weight_value_.clear();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = solids.position[i];
    const auto ijk = grid_.cell_of(x);
    const std::size_t c = grid_.cell_id(ijk[0], ijk[1], ijk[2]);
    cell_of_solid_[i] = c;
    FluidAtSolid& s = samples_[i];
    s.in_fluid = true;
    if (kernel_) {
      // eps_i and u_f,i with the weights that spread the sphere's volume (and its F_D back).
      double eps = 0.0;
      Vec3 u;
      kernel_->for_each_weight(x, [&](std::size_t cell, double w) {
        weight_cell_.push_back(static_cast<std::uint32_t>(cell));
        weight_value_.push_back(w);
        eps += w * fluid_fraction_[cell];
        if (sampling_ == fvm::VelocitySampling::cell) u += w * cell_velocity(cell);
      });
      weight_start_.push_back(static_cast<std::uint32_t>(weight_cell_.size()));
      s.fluid_fraction = eps;
      s.fluid_velocity = sampling_ == fvm::VelocitySampling::cell ? u : fluid.velocity_at(x, sampling_);
    } else {
      s.fluid_fraction = fluid_fraction_[c];  // eps_i: the cell containing the sphere (the paper)
      s.fluid_velocity =
          sampling_ == fvm::VelocitySampling::cell ? cell_velocity(c) : fluid.velocity_at(x, sampling_);
    }
    const double d = 2.0 * solids.radius[i];
    interactions_[i] = interaction_force(*drag_, s, solids.velocity[i], d, solids.volume[i], physics_);
    DragInput in;
    in.relative_velocity = s.fluid_velocity - solids.velocity[i];
    in.diameter = d;
    in.fluid_fraction = s.fluid_fraction;
    in.fluid_density = physics_.fluid_density;
    in.fluid_viscosity = physics_.fluid_viscosity;
    coefficient_[i] = drag_->evaluate(in).coefficient;
  }
}

void FvmSolidCoupling::momentum_source(std::vector<Vec3>& S, std::vector<double>& K) const {
  const double inverse_volume = 1.0 / grid_.cell_volume();
  S.assign(grid_.cell_count(), Vec3{});
  K.assign(grid_.cell_count(), 0.0);
  if (drag_share_source_) {
    drag_share_source(S, K);
    return;
  }
  for (std::size_t i = 0; i < cell_of_solid_.size(); ++i) {
    if (kernel_) {  // the weights sample() used, at the same positions
      for (std::uint32_t q = weight_start_[i]; q < weight_start_[i + 1]; ++q) {
        const std::size_t c = weight_cell_[q];
        const double w = weight_value_[q];
        K[c] += w * coefficient_[i] * inverse_volume;
        S[c] += w * coefficient_[i] * inverse_volume * solid_velocity_[i];
      }
      continue;
    }
    const std::size_t c = cell_of_solid_[i];
    K[c] += coefficient_[i] * inverse_volume;
    S[c] += coefficient_[i] * inverse_volume * solid_velocity_[i];
  }
  if (!has_extra_forces_) return;
  // Lift and added mass: the fluid receives -F_x,i (unscaled), shared as F_D is.
  for (std::size_t i = 0; i < cell_of_solid_.size(); ++i) {
    const Vec3 f = interactions_[i].extra_unscaled * inverse_volume;
    if (kernel_) {
      for (std::uint32_t q = weight_start_[i]; q < weight_start_[i + 1]; ++q) S[weight_cell_[q]] -= weight_value_[q] * f;
      continue;
    }
    S[cell_of_solid_[i]] -= f;
  }
}

// The drag share each solid felt, s_i F_D,i (F_D the mean of the DEM
// sub-steps after replace_drag), spread with the weights of sample(); the
// fluid receives it with eps_f on the faces (fvm_solver.hpp). Lift and added
// mass join as -F_x,i / eps_i, so that eps_f brings them back near -F_x,i.
void FvmSolidCoupling::drag_share_source(std::vector<Vec3>& S, std::vector<double>& K) const {
  const double inverse_volume = 1.0 / grid_.cell_volume();
  for (std::size_t i = 0; i < cell_of_solid_.size(); ++i) {
    const SolidInteraction& s = interactions_[i];
    const double k = s.drag_share * coefficient_[i] * inverse_volume;
    Vec3 f = (s.drag_share * inverse_volume) * s.drag;
    if (has_extra_forces_) f += (inverse_volume / samples_[i].fluid_fraction) * s.extra_unscaled;
    const auto add = [&](std::size_t c, double w) {
      K[c] += w * k;
      S[c] -= w * f;
    };
    if (kernel_) {
      for (std::uint32_t q = weight_start_[i]; q < weight_start_[i + 1]; ++q) add(weight_cell_[q], weight_value_[q]);
      continue;
    }
    add(cell_of_solid_[i], 1.0);
  }
}

void FvmSolidCoupling::use_pressure_gradient(std::span<const Vec3> gradient, const dem::ParticleStore& solids) {
  for (std::size_t i = 0; i < interactions_.size(); ++i) {
    coupling::use_pressure_gradient(interactions_[i], gradient[i], solids.volume[i]);
  }
}

void FvmSolidCoupling::add_forces(std::span<const Vec3> on_solid, std::span<const Vec3> unscaled) {
  for (std::size_t i = 0; i < interactions_.size(); ++i) coupling::add_force(interactions_[i], on_solid[i], unscaled[i]);
  has_extra_forces_ = true;
}

void FvmSolidCoupling::replace_drag(std::span<const Vec3> drag) {
  for (std::size_t i = 0; i < interactions_.size(); ++i) {
    coupling::replace_drag(interactions_[i], drag[i]);
    if (coefficient_[i] > 0.0) solid_velocity_[i] = samples_[i].fluid_velocity - drag[i] / coefficient_[i];
  }
}

Vec3 FvmSolidCoupling::total_drag() const {
  Vec3 sum;
  for (const auto& s : interactions_) sum += s.drag;
  return sum;
}

}  // namespace laden::coupling
