#include "rate_evaluator.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "pair_lanes.hpp"
#include "vector_units.hpp"

namespace laden::sph {

DensityDiffusion density_diffusion_terms(const RateParameters& parameters, const Domain& domain, double h) {
  const double c = parameters.eos.sound_speed;
  // The hydrostatic part of the density difference, rho0 g . r_ab / c^2, only
  // along axes that are not periodic: along a periodic axis the body force
  // is balanced by viscosity or drag, never by a density gradient (the
  // driven Poiseuille and cylinder-lattice flows).
  Vec3 hydrostatic = parameters.eos.reference_density / (c * c) * parameters.gravity;
  for (int axis = 0; axis < 3; ++axis)
    if (domain.periodic[axis]) hydrostatic[axis] = 0.0;
  return DensityDiffusion{2.0 * parameters.density_diffusion * h * c, hydrostatic};
}

ArtificialViscosity artificial_viscosity_terms(const RateParameters& parameters, double h) {
  return ArtificialViscosity{parameters.artificial_viscosity * parameters.eos.sound_speed * h, 0.01 * h * h};
}

RateEvaluator::RateEvaluator(const Kernel& kernel, const Domain& domain, RateParameters parameters)
    : kernel_(kernel), domain_(domain), parameters_(parameters) {
  if (!sph_lanes_run(parameters_.lanes, this_processor()))
    throw std::invalid_argument("RateParameters::lanes = " + std::to_string(parameters_.lanes) +
                                ": not a pair-loop build this processor runs");
}

void RateEvaluator::PairBatch::resize(std::size_t size) {
  for (auto* v : {&dx, &dy, &dz, &r2}) v->resize(size);
  partner.resize(size);
}

template <bool with_diffusion, bool with_gradient, class K>
void RateEvaluator::pair_loop(const K& kernel_in, const FluidPairList& list, std::size_t n) {
  const int threads = omp_get_max_threads();
  thread_rates_.resize(threads);
  thread_start_.assign(threads + 1, n);
  // Blocks of equal pair count.
  const auto& start = list.starts();
  const std::size_t pairs = list.pair_count();
  thread_start_[0] = 0;
  for (int t = 1; t < threads; ++t) {
    const std::size_t target = pairs * t / threads;
    thread_start_[t] = std::lower_bound(start.begin(), start.end() - 1, static_cast<std::uint32_t>(target)) -
                       start.begin();
  }
  for (int t = 1; t <= threads; ++t) thread_start_[t] = std::max(thread_start_[t], thread_start_[t - 1]);
  thread_start_[threads] = n;

  PairLoopContext shared;
  shared.start = start.data();
  shared.partner = list.partner_indices().data();
  shared.in = inputs_.data();
  const double h = kernel_in.h;
  shared.support2 = kernel_in.support() * kernel_in.support();
  shared.nu = parameters_.kinematic_viscosity;
  shared.delta2 = parameters_.delta_ratio * parameters_.delta_ratio * h * h;
  shared.r_floor = 1e-9 * h;
  for (int axis = 0; axis < 3; ++axis) {
    shared.periodic[axis] = domain_.periodic[axis];
    shared.length[axis] = domain_.hi[axis] - domain_.lo[axis];
    shared.any_periodic = shared.any_periodic || domain_.periodic[axis];
  }
  shared.diffusion = density_diffusion_terms(parameters_, domain_, h);
  shared.artificial = artificial_viscosity_terms(parameters_, h);
  shared.wall_index = wall_index_.data();
  shared.near_wall = near_wall_.data();
  thread_batches_.resize(threads);
  const int lanes = parameters_.lanes;

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // A smaller team than asked for: the last thread takes the remainder.
    const std::size_t lo = thread_start_[t];
    const std::size_t hi = (t == nt - 1) ? n : thread_start_[t + 1];
    auto& rates_buffer = thread_rates_[t];
    rates_buffer.resize(n);
    std::fill(rates_buffer.begin() + static_cast<std::ptrdiff_t>(lo), rates_buffer.end(), PairRate{});
    auto& gradients_buffer = thread_gradients_[t];
    if constexpr (with_gradient) gradients_buffer.assign(list.wall_particles().size(), GradientSums{});
    std::uint32_t most = 0;
    for (std::size_t a = lo; a < hi; ++a) most = std::max(most, start[a + 1] - start[a]);
    PairBatch& batch = thread_batches_[t];
    batch.resize(most + 16);  // padding to a whole pack, and a pack of slack
    PairLoopContext context = shared;
    context.gradients = gradients_buffer.data();
    context.rates = rates_buffer.data();
    context.batch_partner = batch.partner.data();
    context.batch_dx = batch.dx.data();
    context.batch_dy = batch.dy.data();
    context.batch_dz = batch.dz.data();
    context.batch_r2 = batch.r2.data();
    const K kernel = kernel_in;  // in the region: not reached through a pointer to shared data
    if (lanes == 8)
      lanes8::particle_range<with_diffusion, with_gradient>(kernel, context, lo, hi);
    else if (lanes == 4)
      lanes4::particle_range<with_diffusion, with_gradient>(kernel, context, lo, hi);
    else
      lanes2::particle_range<with_diffusion, with_gradient>(kernel, context, lo, hi);
#pragma omp barrier
    // Add the other threads' buffers to thread 0's, in thread order, each
    // thread reducing its own slice of particles.
    const std::size_t slo = n * t / nt, shi = n * (t + 1) / nt;
    auto& total = thread_rates_[0];
    for (int u = 1; u < nt; ++u) {
      const auto& other = thread_rates_[u];
      const std::size_t from = std::max(slo, thread_start_[u]);
      for (std::size_t a = from; a < shi; ++a) {
        total[a].acceleration += other[a].acceleration;
        total[a].density_rate += other[a].density_rate;
      }
    }
    if constexpr (with_gradient) {
      const std::size_t count = list.wall_particles().size();
      const std::size_t glo = count * t / nt, ghi = count * (t + 1) / nt;
      auto& first = thread_gradients_[0];
      for (int u = 1; u < nt; ++u)
        for (std::size_t q = glo; q < ghi; ++q)
          for (int c = 0; c < 3; ++c) first[q].G[c] += thread_gradients_[u][q].G[c];
      for (int u = 1; u < nt; ++u)
        for (std::size_t q = glo; q < ghi; ++q)
          for (int c = 0; c < 6; ++c) first[q].M[c] += thread_gradients_[u][q].M[c];
    }
  }
}

namespace {

// Solves M g = G for the symmetric positive matrix M (upper triangle
// m00 m01 m02 m11 m12 m22); zero when M is singular (too few neighbours).
Vec3 solve_symmetric(const double m[6], const Vec3& G, int dimension) {
  if (dimension == 2) {
    const double det = m[0] * m[3] - m[1] * m[1];
    if (!(std::abs(det) > 1e-12 * (m[0] * m[3]))) return Vec3{};
    return Vec3{(m[3] * G.x - m[1] * G.y) / det, (m[0] * G.y - m[1] * G.x) / det, 0.0};
  }
  const double a = m[0], b = m[1], c = m[2], d = m[3], e = m[4], f = m[5];
  const double c00 = d * f - e * e, c01 = c * e - b * f, c02 = b * e - c * d;
  const double det = a * c00 + b * c01 + c * c02;
  if (!(std::abs(det) > 1e-12 * a * d * f)) return Vec3{};
  const double c11 = a * f - c * c, c12 = b * c - a * e, c22 = a * d - b * b;
  return Vec3{(c00 * G.x + c01 * G.y + c02 * G.z) / det, (c01 * G.x + c11 * G.y + c12 * G.z) / det,
              (c02 * G.x + c12 * G.y + c22 * G.z) / det};
}

}  // namespace

void RateEvaluator::wall_loop(FluidParticles& p, const FluidPairList& list, const std::vector<WallSurface>& walls,
                              const GhostLattice& lattice) {
  const auto& contacts = list.wall_contacts();
  const auto& particles = list.wall_particles();
  const std::size_t count = particles.size();
  const GhostPhysics physics{parameters_.kinematic_viscosity, parameters_.gravity, parameters_.wall_min_distance};
  auto& total = thread_rates_[0];
  // Each particle with wall contacts is handled by one thread.
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t q = 0; q < count; ++q) {
    const std::uint32_t a = particles[q];
    Vec3 gradient;
    if (parameters_.tangential_pressure_gradient) {
      const GradientSums& g = thread_gradients_[0][q];
      gradient = solve_symmetric(g.M, Vec3{g.G[0], g.G[1], g.G[2]}, domain_.dimension);
    }
    const GhostParticleState state{p.velocity[a], p.density[a], p.pressure[a], gradient};
    constexpr int max_planes = 8;
    TangentPlane planes[max_planes], others[max_planes];
    const std::size_t first = list.contact_start(q);
    const int listed = static_cast<int>(std::min<std::size_t>(list.contact_start(q + 1) - first, max_planes));
    for (int e = 0; e < listed; ++e) planes[e] = walls[contacts[first + e].wall].tangent_plane(p.position[a], domain_);
    GhostRates rates;
    for (int e = 0; e < listed; ++e) {
      int other_count = 0;
      for (int o = 0; o < listed; ++o)
        if (o != e) others[other_count++] = planes[o];
      add_wall_ghosts(lattice, state, planes[e], walls[contacts[first + e].wall], planes, e, others, other_count,
                      physics, rates);
    }
    PairRate& rate = total[list.rank()[a]];
    rate.acceleration += rates.acceleration;
    rate.density_rate += rates.density_rate;
  }
}

void RateEvaluator::evaluate(FluidParticles& p, const FluidPairList& list, const std::vector<WallSurface>& walls,
                             const GhostLattice& lattice) {
  const std::size_t n = p.size();
  inputs_.resize(n);
  const auto& eos = parameters_.eos;
  // The pair loop works in the list's cell order (fluid_pair_list.hpp):
  // inputs_, the rates and the wall flags are by sorted index k.
  const auto& order = list.order();
  const auto& rank = list.rank();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = order[k];
    const double rho = p.density[a], eps = p.fluid_fraction[a];
    p.pressure[a] = eos.pressure(rho, eps);  // eq:state
    inputs_[k] = PairInput{p.position[a], p.velocity[a], p.pressure[a] / (rho * rho), 1.0 / rho, p.mass[a], rho / eps, eps};
  }
  const bool gradient = parameters_.tangential_pressure_gradient && !list.wall_particles().empty();
  if (gradient && near_wall_version_ != list.version()) {
    // Both depend on the list only.
    wall_index_.assign(n, -1);
    for (std::size_t q = 0; q < list.wall_particles().size(); ++q)
      wall_index_[rank[list.wall_particles()[q]]] = static_cast<std::int32_t>(q);
    near_wall_.assign(n, 0);
    const auto& start = list.starts();
    const auto& partner = list.partner_indices();
#pragma omp parallel for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
      bool near = wall_index_[a] >= 0;
      for (std::uint32_t k = start[a]; k < start[a + 1] && !near; ++k) near = wall_index_[partner[k]] >= 0;
      near_wall_[a] = near ? 1 : 0;
    }
    near_wall_version_ = list.version();
  }
  thread_gradients_.resize(omp_get_max_threads());
  std::visit(
      [&](const auto& k) {
        const bool diffusion = parameters_.density_diffusion > 0.0;
        if (diffusion && gradient) pair_loop<true, true>(k, list, n);
        if (diffusion && !gradient) pair_loop<true, false>(k, list, n);
        if (!diffusion && gradient) pair_loop<false, true>(k, list, n);
        if (!diffusion && !gradient) pair_loop<false, false>(k, list, n);
      },
      kernel_);
  wall_loop(p, list, walls, lattice);
  const auto& total = thread_rates_[0];
  const Vec3 g = parameters_.gravity;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    const PairRate& rate = total[rank[a]];
    p.density_rate[a] = rate.density_rate;
    p.acceleration[a] = rate.acceleration + g + p.external_force[a] / p.mass[a];
  }
}

}  // namespace laden::sph
