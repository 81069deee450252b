// Rigid clumps: a spinning clump in free flight keeps its momentum, angular
// momentum, kinetic energy and shape until it hits a wall; the paper's porous
// block settles onto the floor as one solid block.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../../unit/dem/dem_test_support.hpp"
#include "sphere_generators.hpp"

namespace laden::dem {
namespace {

using namespace testing;

constexpr double r = 0.002, rho = 1200.0, spacing = 0.00533;

ContactModel model() { return linear_model(2000.0, "restitution", 0.5, "linear_coulomb", 0.5 * rho * sphere_volume(r)); }

ParticleStore block(Vec3 origin, std::array<int, 3> counts, Vec3 v, Vec3 w, bool clump) {
  ParticleStore p;
  BlockSpec b;
  b.origin = origin;
  b.counts = counts;
  b.spacing = {spacing, spacing, spacing};
  b.radius = r;
  b.density = rho;
  b.velocity = v;
  b.angular_velocity = w;
  b.clump = clump ? 0 : no_clump;
  add_block(p, b);
  return p;
}

double distance(const DemSolver& s, std::int64_t a, std::int64_t b) {
  const auto& p = s.particles();
  return norm(p.position[p.index_of(a)] - p.position[p.index_of(b)]);
}

TEST(DemClump, ConservesMomentumUntilItHitsAWall) {
  const Domain domain = box({0.0, -0.1, -0.1}, {0.2, 0.1, 0.1}, "xlo");
  // A 4 x 2 x 1 block (unequal principal moments) spinning about a skew axis, moving towards x = 0.
  ParticleStore p = block({0.05, 0.0, 0.0}, {4, 2, 1}, {-0.5, 0.05, 0.0}, {3.0, 5.0, 20.0}, true);
  DemSolver solver(domain, model(), settings(1e-6, {}, 0.1 * r), p);
  const ClumpSet& c = solver.clumps();
  ASSERT_EQ(c.count(), 1u);
  const Vec3 P0 = c.momentum(0), L0 = c.angular_momentum(0);
  const double E0 = c.kinetic_energy(0);
  const double d01 = distance(solver, 0, 1), d07 = distance(solver, 0, 7);
  double worst_p = 0.0, worst_l = 0.0, worst_e = 0.0, worst_shape = 0.0;
  bool hit = false;
  for (int k = 0; k < 200000 && !hit; ++k) {
    solver.step();
    if (solver.contact_counts().walls > 0) {
      hit = true;
      break;
    }
    worst_p = std::max(worst_p, norm(c.momentum(0) - P0) / norm(P0));
    worst_l = std::max(worst_l, norm(c.angular_momentum(0) - L0) / norm(L0));
    worst_e = std::max(worst_e, std::fabs(c.kinetic_energy(0) - E0) / E0);
    worst_shape = std::max({worst_shape, std::fabs(distance(solver, 0, 1) / d01 - 1.0),
                            std::fabs(distance(solver, 0, 7) / d07 - 1.0)});
  }
  std::printf("free flight to t = %.4f s: momentum %.1e, angular momentum %.1e, energy %.1e, shape %.1e\n",
              solver.time(), worst_p, worst_l, worst_e, worst_shape);
  ASSERT_TRUE(hit) << "the clump never reached the wall";
  EXPECT_LT(worst_p, 1e-14);
  EXPECT_LT(worst_l, 1e-14);
  EXPECT_LT(worst_e, 1e-6);
  EXPECT_LT(worst_shape, 1e-12);
  // The wall turns it round.
  for (int k = 0; k < 20000; ++k) solver.step();
  EXPECT_GT(c.momentum(0).x, 0.0);
  EXPECT_GT(norm(c.momentum(0) - P0), 0.5 * norm(P0));
}

TEST(DemClump, TwoClumpsCollidingConserveTotalMomentum) {
  const Domain domain = box({-0.1, -0.1, -0.1}, {0.1, 0.1, 0.1});
  ParticleStore p = block({-0.02, 0.0, 0.0}, {2, 2, 2}, {0.3, 0.0, 0.0}, {0.0, 0.0, 4.0}, true);
  BlockSpec other;
  other.origin = {0.01, 0.003, 0.001};
  other.counts = {3, 1, 2};
  other.spacing = {spacing, spacing, spacing};
  other.radius = r;
  other.density = rho;
  other.velocity = {-0.2, 0.0, 0.0};
  other.clump = 1;
  add_block(p, other);
  DemSolver solver(domain, model(), settings(1e-6, {}, 0.1 * r), p);
  const ClumpSet& c = solver.clumps();
  const Vec3 P0 = c.momentum(0) + c.momentum(1);
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    solver.step();
    touched = touched || solver.contact_counts().pairs > 0;
  }
  ASSERT_TRUE(touched);
  EXPECT_LT(norm(c.momentum(0) + c.momentum(1) - P0), 1e-12 * norm(P0));
  EXPECT_GT(c.momentum(1).x, 0.0);  // the lighter clump is thrown back
}

TEST(DemClump, PorousBlockSettlesAsOneSolidBlock) {
  // A smaller copy of the paper's block (7 x 7 x 4 of its 21 x 21 x 10), periodic sides, floor below.
  const double width = 7 * spacing;
  const Domain domain = box({0.0, 0.0, 0.0}, {width, width, 0.1}, "zlo", "xy");
  ParticleStore p = block({0.5 * spacing, 0.5 * spacing, 0.01}, {7, 7, 4}, {}, {}, true);
  SolverSettings st = settings(1e-5, {0.0, 0.0, -9.81}, 0.1 * r);
  st.t_damp = 0.05;
  DemSolver solver(domain, model(), st, p);
  const double d_diag = distance(solver, 0, 7 * 7 * 4 - 1);
  solver.advance(0.3);
  const ClumpSet& c = solver.clumps();
  const auto& q = solver.particles();
  double lowest = 1.0;
  for (std::size_t i = 0; i < q.owned(); ++i) lowest = std::min(lowest, q.position[i].z);
  EXPECT_NEAR(lowest, r, 0.05 * r);                        // resting on the floor
  EXPECT_LT(norm(c.velocity(0)), 1e-3);                     // at rest
  EXPECT_NEAR(distance(solver, 0, 7 * 7 * 4 - 1) / d_diag, 1.0, 1e-12);  // rigid
  EXPECT_EQ(solver.contact_counts().walls, 49u);            // the whole bottom layer
}

}  // namespace
}  // namespace laden::dem
