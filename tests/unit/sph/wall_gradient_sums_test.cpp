// The wall-gradient sums of the fluid pair loop (pair_loop_context.hpp,
// Randles & Libersky 1996): for every particle with a wall contact,
//   G = sum_b V_b (p_b - p_a) grad_a W_ab,   M = sum_b V_b (r_b - r_a) (x) grad_a W_ab,
// with grad_a W_ab = F(r_ab) r_ab (kernel.hpp),
// summed here pair by pair over every other particle (no list, no lanes)
// and compared with what each lane build of the loop gives. A jittered
// lattice, periodic along x and y, on a ghost floor.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "fluid_pair_list.hpp"
#include "ghost_lattice.hpp"
#include "rate_evaluator.hpp"
#include "vector_units.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

constexpr double rho0 = 1000.0, dx = 0.01;
constexpr int n = 10;

Domain column() {
  Domain d;
  d.dimension = 3;
  d.lo = Vec3{0, 0, 0};
  d.hi = Vec3{n * dx, n * dx, 2.0 * n * dx};
  d.periodic = {true, true, false};
  WallPlane floor;
  floor.name = "zlo";
  floor.point = d.lo;
  floor.normal = Vec3{0, 0, 1};
  d.walls.push_back(floor);
  return d;
}

FluidParticles jittered_fluid() {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FluidParticles p;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x{(i + 0.5 + 0.15 * u(rng)) * dx, (j + 0.5 + 0.15 * u(rng)) * dx, (k + 0.5 + 0.15 * u(rng)) * dx};
        p.add(x, 0.05 * Vec3{u(rng), u(rng), u(rng)}, rho0 * (1.0 + 0.02 * u(rng)), rho0 * dx * dx * dx);
        p.fluid_fraction.back() = 0.9 + 0.1 * u(rng);
        p.density.back() *= p.fluid_fraction.back();
      }
  return p;
}

}  // namespace

TEST(WallGradientSums, EveryLaneBuildMatchesThePairByPairSums) {
  const Domain domain = column();
  const Kernel kernel = make_kernel("cubic_spline", 1.5 * dx, 3);
  const auto& spline = std::get<CubicSpline>(kernel);
  const auto walls = walls_from_domain(domain);
  for (int lanes : {2, 4, 8}) {
    if (!sph_lanes_run(lanes, this_processor())) continue;
    SCOPED_TRACE(std::to_string(lanes) + " lanes");
    RateParameters parameters;
    parameters.eos = {rho0, 20.0, 7.0, 0.0};
    parameters.gravity = Vec3{0, 0, -9.81};
    parameters.lanes = lanes;
    FluidParticles p = jittered_fluid();
    FluidPairList list(domain, spline.support(), 0.3 * dx);
    list.build(p.position, walls);
    RateEvaluator evaluator(kernel, domain, parameters);
    const GhostLattice lattice(kernel, dx, 3, 0.1);
    evaluator.evaluate(p, list, walls, lattice);
    const auto& sums = evaluator.wall_gradient_sums();
    const auto& wall_particles = list.wall_particles();
    ASSERT_EQ(sums.size(), wall_particles.size());
    ASSERT_GT(wall_particles.size(), std::size_t{n * n});  // at least the bottom layer
    for (std::size_t q = 0; q < wall_particles.size(); ++q) {
      const std::size_t a = wall_particles[q];
      double G[3] = {0, 0, 0}, M[6] = {0, 0, 0, 0, 0, 0};
      for (std::size_t b = 0; b < p.size(); ++b) {
        if (b == a) continue;
        const Vec3 d = domain.minimum_image(p.position[a] - p.position[b]);
        const double r = norm(d);
        if (r >= spline.support()) continue;
        const double w = p.mass[b] / p.density[b] * spline.gradient_over_r(r);
        const double p_diff = p.pressure[b] - p.pressure[a];
        for (int e = 0; e < 3; ++e) G[e] += w * p_diff * d[e];
        const double dd[6] = {d.x * d.x, d.x * d.y, d.x * d.z, d.y * d.y, d.y * d.z, d.z * d.z};
        for (int e = 0; e < 6; ++e) M[e] -= w * dd[e];
      }
      double G_scale = 0.0, M_scale = 0.0;
      for (int e = 0; e < 3; ++e) G_scale = std::max(G_scale, std::abs(G[e]));
      for (int e = 0; e < 6; ++e) M_scale = std::max(M_scale, std::abs(M[e]));
      ASSERT_GT(M_scale, 0.1);  // M ~ the identity for a full support
      for (int e = 0; e < 3; ++e) EXPECT_NEAR(sums[q].G[e], G[e], 1e-10 * G_scale + 1e-12) << "particle " << a;
      for (int e = 0; e < 6; ++e) EXPECT_NEAR(sums[q].M[e], M[e], 1e-10 * M_scale) << "particle " << a;
    }
  }
}
