#include "wcsph_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace laden::sph {

WcsphSolver::WcsphSolver(WcsphParameters parameters, const Kernel& kernel, const Domain& domain,
                         std::vector<WallSurface> walls, FluidParticles particles)
    : parameters_(parameters),
      kernel_(kernel),
      domain_(domain),
      walls_(std::move(walls)),
      particles_(std::move(particles)),
      lattice_(kernel, parameters.spacing, domain.dimension, parameters.rates.delta_ratio),
      list_(domain, kernel_support(kernel), parameters.neighbour_skin),
      evaluator_(kernel, domain, parameters.rates) {
  if (!(parameters.spacing > 0.0)) throw std::invalid_argument("WcsphSolver: spacing must be positive");
  if (parameters.wall_model == WallModel::adami) {
    const double support = kernel_support(kernel);
    const double plane_z = particles_.size() > 0 ? particles_.position[0].z : domain.lo.z;
    adami_ = std::make_unique<AdamiWalls>(kernel, domain, walls_,
                                          build_wall_particles(domain, walls_, parameters.spacing, support, plane_z),
                                          list_.reach(), parameters.rates);
  }
}

void WcsphSolver::evaluate() {
  evaluator_.evaluate(particles_, list_, ghost_walls(), lattice_);
  if (adami_) adami_->add_rates(particles_);
}

void WcsphSolver::build_lists(std::span<const Vec3> positions) {
  list_.build(positions, ghost_walls());
  if (adami_) adami_->build(positions);
}

void WcsphSolver::initialize() {
  build_lists(particles_.position);
  ++builds_;
  evaluate();
}

void WcsphSolver::restore(FluidParticles particles, const std::vector<Vec3>& reference_positions) {
  particles.require_consistent(reference_positions.size());
  particles_ = std::move(particles);
  build_lists(reference_positions);
  // Pressures are derived; recompute them from the restored densities.
  const auto& eos = parameters_.rates.eos;
  for (std::size_t a = 0; a < particles_.size(); ++a)
    particles_.pressure[a] = eos.pressure(particles_.density[a], particles_.fluid_fraction[a]);
}

double WcsphSolver::stable_time_step() const {
  const auto& p = particles_;
  double max_speed2 = 0.0, max_acc2 = 0.0;
  const std::size_t n = p.owned();
#pragma omp parallel for reduction(max : max_speed2, max_acc2) schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    max_speed2 = std::max(max_speed2, norm2(p.velocity[a]));
    max_acc2 = std::max(max_acc2, norm2(p.acceleration[a]));
  }
  const auto& r = parameters_.rates;
  return parameters_.time_step.step(kernel_smoothing_length(kernel_), r.eos.sound_speed, std::sqrt(max_speed2),
                                    r.kinematic_viscosity, std::sqrt(max_acc2));
}

void WcsphSolver::advance(double dt) {
  auto& p = particles_;
  const std::size_t n = p.owned();
  half_velocity_.resize(n);
  half_density_.resize(n);
  const double half = 0.5 * dt;
  const bool two_d = domain_.dimension == 2;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    half_velocity_[a] = p.velocity[a] + half * p.acceleration[a];
    half_density_[a] = p.density[a] + half * p.density_rate[a];
    Vec3 x = p.position[a] + dt * half_velocity_[a];
    if (two_d) x.z = p.position[a].z;
    p.position[a] = domain_.wrap(x);
    // Predicted state at t_{n+1} for the evaluation.
    p.velocity[a] = half_velocity_[a] + half * p.acceleration[a];
    p.density[a] = half_density_[a] + half * p.density_rate[a];
  }
  if (list_.needs_rebuild(p.position)) {
    build_lists(p.position);
    ++builds_;
  }
  evaluate();
  const auto& eos = parameters_.rates.eos;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    p.velocity[a] = half_velocity_[a] + half * p.acceleration[a];
    if (two_d) p.velocity[a].z = 0.0;
    p.density[a] = half_density_[a] + half * p.density_rate[a];
    p.pressure[a] = eos.pressure(p.density[a], p.fluid_fraction[a]);
  }
}

void WcsphSolver::scale_velocities(double factor) {
  for (auto& v : particles_.velocity) v *= factor;
}

void WcsphSolver::check(double time) {
  const double c = parameters_.rates.eos.sound_speed;
  check_stability(particles_, time, parameters_.rates.eos.reference_density, c, parameters_.limits, domain_, walls_);
  if (warned_fast_flow_) return;
  if (auto warning = fast_flow_warning(particles_, time, c, parameters_.limits, domain_, walls_)) {
    warnings_.push_back(std::move(*warning));
    warned_fast_flow_ = true;
  }
}

}  // namespace laden::sph
