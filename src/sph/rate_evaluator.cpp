#include "rate_evaluator.hpp"

#include <omp.h>

#include <algorithm>

namespace laden::sph {

RateEvaluator::RateEvaluator(const Kernel& kernel, const Domain& domain, RateParameters parameters)
    : kernel_(kernel), domain_(domain), parameters_(parameters) {}

template <class K>
void RateEvaluator::pair_loop(const K& kernel, const NeighbourList& list, std::size_t n) {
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

  const double support2 = kernel.support() * kernel.support();
  const double nu = parameters_.kinematic_viscosity;
  const double h = kernel.h;
  const double delta2 = parameters_.delta_ratio * parameters_.delta_ratio * h * h;
  const bool periodic = domain_.periodic[0] || domain_.periodic[1] || domain_.periodic[2];
  const std::uint32_t* partner = list.partner_indices().data();
  const PairInput* in = inputs_.data();

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    // A smaller team than asked for: the last thread takes the remainder.
    const std::size_t lo = thread_start_[t];
    const std::size_t hi = (t == nt - 1) ? n : thread_start_[t + 1];
    auto& rates = thread_rates_[t];
    rates.resize(n);
    std::fill(rates.begin() + static_cast<std::ptrdiff_t>(lo), rates.end(), PairRate{});
    for (std::size_t a = lo; a < hi; ++a) {
      const PairInput& pa = in[a];
      PairRate rate_a = rates[a];
      for (std::uint32_t k = start[a]; k < start[a + 1]; ++k) {
        const std::uint32_t b = partner[k];
        const PairInput& pb = in[b];
        Vec3 d = pa.position - pb.position;
        if (periodic) d = domain_.minimum_image(d);
        const double r2 = norm2(d);
        if (r2 >= support2) continue;
        const double F = kernel.gradient_over_r(std::sqrt(r2));
        add_pair(pa, pb, d, r2, F, nu, delta2, rate_a, rates[b]);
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
  }
}

void RateEvaluator::wall_loop(FluidParticles& p, const NeighbourList& list, const std::vector<WallSurface>& walls,
                              const GhostLattice& lattice) {
  const auto& contacts = list.wall_contacts();
  const std::size_t count = contacts.size();
  const GhostPhysics physics{parameters_.kinematic_viscosity, parameters_.gravity, parameters_.wall_min_distance};
  auto& total = thread_rates_[0];
  // Contacts are sorted by particle; a particle's contacts go to one thread.
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < count; ++c) {
    if (c > 0 && contacts[c - 1].particle == contacts[c].particle) continue;
    const std::uint32_t a = contacts[c].particle;
    const GhostParticleState state{p.velocity[a], p.density[a], p.pressure[a]};
    TangentPlane planes[8];
    int listed = 0;
    GhostRates rates;
    for (std::size_t e = c; e < count && contacts[e].particle == a; ++e) {
      const WallSurface& wall = walls[contacts[e].wall];
      const TangentPlane plane = wall.tangent_plane(p.position[a], domain_);
      add_wall_ghosts(lattice, state, plane, wall, planes, listed, physics, rates);
      if (listed < 8) planes[listed++] = plane;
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
    const double rho = p.density[a];
    p.pressure[a] = eos.pressure(rho, p.fluid_fraction[a]);  // eq:state
    inputs_[a] = PairInput{p.position[a], p.velocity[a], p.pressure[a] / (rho * rho), 1.0 / rho, p.mass[a], 0.0};
  }
  std::visit([&](const auto& k) { pair_loop(k, list, n); }, kernel_);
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
