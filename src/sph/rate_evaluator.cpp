#include "rate_evaluator.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <span>

#include "simd_pack.hpp"

namespace laden::sph {

RateEvaluator::RateEvaluator(const Kernel& kernel, const Domain& domain, RateParameters parameters)
    : kernel_(kernel), domain_(domain), parameters_(parameters) {}

void RateEvaluator::PairBatch::resize(std::size_t size) {
  for (auto* v : {&dx, &dy, &dz, &r2, &F, &viscous_F}) v->resize(size);
  partner.resize(size);
}

template <bool with_diffusion, bool with_gradient, class K>
void RateEvaluator::pair_loop(const K& kernel_in, const NeighbourList& list, std::size_t n) {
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

  // Constants of the loop, made private to each thread (with the kernel): the
  // compiler cannot prove that the stores to the rate buffers leave shared
  // doubles alone, and would reload them (and redo 1/h) at every pair.
  const double support2 = kernel_in.support() * kernel_in.support();
  const double nu = parameters_.kinematic_viscosity;
  const double h = kernel_in.h;
  const double delta2 = parameters_.delta_ratio * parameters_.delta_ratio * h * h;
  const double r_floor = 1e-9 * h;  // below it 1/r is unused (the kernels' inner piece)
  bool periodic[3];
  double length[3];
  for (int axis = 0; axis < 3; ++axis) {
    periodic[axis] = domain_.periodic[axis];
    length[axis] = domain_.hi[axis] - domain_.lo[axis];
  }
  using Pack = DoublePack;
  const bool any_periodic = periodic[0] || periodic[1] || periodic[2];
  const std::uint32_t* partner = list.partner_indices().data();
  const PairInput* in = inputs_.data();
  const double c = parameters_.eos.sound_speed;
  // The hydrostatic part of the density difference, rho0 g . r_ab / c^2, only
  // along axes that are not periodic: along a periodic axis the body force
  // is balanced by viscosity or drag, never by a density gradient (the
  // driven Poiseuille and cylinder-lattice flows).
  Vec3 hydrostatic = parameters_.eos.reference_density / (c * c) * parameters_.gravity;
  for (int axis = 0; axis < 3; ++axis)
    if (domain_.periodic[axis]) hydrostatic[axis] = 0.0;
  const DensityDiffusion diffusion{2.0 * parameters_.density_diffusion * h * c, hydrostatic};
  const ArtificialViscosity artificial{parameters_.artificial_viscosity * c * h, 0.01 * h * h};
  thread_batches_.resize(threads);

#pragma omp parallel num_threads(threads) firstprivate(support2, nu, delta2, r_floor, any_periodic, periodic, length, diffusion, artificial)
  {
    const K kernel = kernel_in;  // in the region: not reached through a pointer to shared data
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // A smaller team than asked for: the last thread takes the remainder.
    const std::size_t lo = thread_start_[t];
    const std::size_t hi = (t == nt - 1) ? n : thread_start_[t + 1];
    auto& rates_buffer = thread_rates_[t];
    rates_buffer.resize(n);
    std::fill(rates_buffer.begin() + static_cast<std::ptrdiff_t>(lo), rates_buffer.end(), PairRate{});
    PairRate* rates = rates_buffer.data();
    auto& gradients_buffer = thread_gradients_[t];
    if constexpr (with_gradient) gradients_buffer.assign(list.wall_particles().size(), GradientSums{});
    GradientSums* gradients = gradients_buffer.data();
    const std::int32_t* wall_index = wall_index_.data();
    std::uint32_t most = 0;
    for (std::size_t a = lo; a < hi; ++a) most = std::max(most, start[a + 1] - start[a]);
    PairBatch& batch = thread_batches_[t];
    batch.resize(most + Pack::width);
    std::uint32_t* batch_partner = batch.partner.data();
    double* bx = batch.dx.data();
    double* by = batch.dy.data();
    double* bz = batch.dz.data();
    double* br2 = batch.r2.data();
    double* bF = batch.F.data();
    double* bviscous = batch.viscous_F.data();
    for (std::size_t a = lo; a < hi; ++a) {
      const PairInput pa = in[a];
      // 1. The partners inside the support, kept without a branch.
      std::size_t m = 0;
      const std::uint32_t end = start[a + 1];  // the batch's stores could alias start[a + 1]
      for (std::uint32_t k = start[a]; k < end; ++k) {
        const std::uint32_t b = partner[k];
        Vec3 d = pa.position - in[b].position;
        if (any_periodic)
          for (int axis = 0; axis < 3; ++axis) {
            if (!periodic[axis]) continue;
            if (d[axis] > 0.5 * length[axis]) d[axis] -= length[axis];
            else if (d[axis] < -0.5 * length[axis]) d[axis] += length[axis];
          }
        const double r2 = norm2(d);
        batch_partner[m] = b;
        bx[m] = d.x;
        by[m] = d.y;
        bz[m] = d.z;
        br2[m] = r2;
        m += r2 < support2 ? 1 : 0;
      }
      // 2. Kernel factors, DoublePack::width pairs at a time (the batch is
      // padded with pairs at the edge of the support): one square root and one
      // division per pair, 1/(r (r^2 + delta^2)) giving both 1/r and
      // r^2/(r^2 + delta^2).
      for (std::size_t j = m; j % Pack::width != 0; ++j) br2[j] = support2;
      for (std::size_t j = 0; j < m; j += Pack::width) {
        const Pack r2 = Pack::load(br2 + j);
        const Pack r = pack_sqrt(r2);
        const Pack r_safe = pack_max(r, r_floor);
        const Pack denominator = r2 + delta2;
        const Pack inverse = Pack(1.0) / (r_safe * denominator);
        const Pack F = kernel.gradient_over_r(r, denominator * inverse);
        F.store(bF + j);
        (F * (r2 * r_safe * inverse)).store(bviscous + j);
      }
      // 3. The pair terms, to a and to each partner.
      PairRate rate_a = rates[a];
      [[maybe_unused]] const std::int32_t qa = with_gradient ? wall_index[a] : -1;
      for (std::size_t j = 0; j < m; ++j) {
        const std::uint32_t b = batch_partner[j];
        const PairInput& pb = in[b];
        const Vec3 d{bx[j], by[j], bz[j]};
        const double F = bF[j];
        add_pair<with_diffusion>(pa, pb, d, F, bviscous[j], nu, diffusion, artificial, rate_a, rates[b]);
        if constexpr (with_gradient) {
          const std::int32_t qb = wall_index[b];
          if (qa >= 0 || qb >= 0) {
            // Randles & Libersky: G = sum V_b (p_b - p_a) grad_a W, M = sum V_b (r_b - r_a) (x) grad_a W.
            const double rho_b = pb.superficial_density(), rho_a = pa.superficial_density();
            const double p_diff = pb.pressure_over_density2 * rho_b * rho_b - pa.pressure_over_density2 * rho_a * rho_a;
            const double dd[6] = {d.x * d.x, d.x * d.y, d.x * d.z, d.y * d.y, d.y * d.z, d.z * d.z};
            // The pair adds to the wall-gradient sums of each side that is near a wall,
            // weighted by the other side's volume V = m / rho.
            const auto accumulate = [&](auto& g, double w) {
              g.G[0] -= w * p_diff * d.x;
              g.G[1] -= w * p_diff * d.y;
              g.G[2] -= w * p_diff * d.z;
              for (int e = 0; e < 6; ++e) g.M[e] += w * dd[e];
            };
            if (qa >= 0) accumulate(gradients[qa], -pb.mass * pb.inverse_density * F);
            if (qb >= 0) accumulate(gradients[qb], -pa.mass * pa.inverse_density * F);
          }
        }
      }
      rates[a] = rate_a;
    }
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

void RateEvaluator::wall_loop(FluidParticles& p, const NeighbourList& list, const std::vector<WallSurface>& walls,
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
    total[a].acceleration += rates.acceleration;
    total[a].density_rate += rates.density_rate;
  }
}

void RateEvaluator::evaluate(FluidParticles& p, const NeighbourList& list, const std::vector<WallSurface>& walls,
                             const GhostLattice& lattice) {
  const std::size_t n = p.size();
  inputs_.resize(n);
  const auto& eos = parameters_.eos;
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    const double rho = p.density[a], eps = p.fluid_fraction[a];
    p.pressure[a] = eos.pressure(rho, eps);  // eq:state
    inputs_[a] = PairInput{p.position[a], p.velocity[a], p.pressure[a] / (rho * rho), 1.0 / rho, p.mass[a], rho / eps, eps};
  }
  const bool gradient = parameters_.tangential_pressure_gradient && !list.wall_particles().empty();
  if (gradient) {
    wall_index_.assign(n, -1);
    for (std::size_t q = 0; q < list.wall_particles().size(); ++q)
      wall_index_[list.wall_particles()[q]] = static_cast<std::int32_t>(q);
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
    p.density_rate[a] = total[a].density_rate;
    p.acceleration[a] = total[a].acceleration + g + p.external_force[a] / p.mass[a];
  }
}

}  // namespace laden::sph
