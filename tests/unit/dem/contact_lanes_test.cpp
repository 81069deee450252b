// The sphere-sphere contacts in SIMD lanes (contact_lanes.hpp) against the
// scalar law: the SSE2 build (the fallback of processors without AVX2, never
// taken on the machines that run CI), the AVX2 build and the scalar
// PairKernel::pair must write the same bits into every pair slot. The packing
// is random and dense, with random stored tangential springs, so every
// branch the lanes turn into selects is taken by some lane: pairs apart and
// touching, springs rotated onto the contact plane and rescaled, Coulomb
// sliding and sticking, contacts across a periodic face.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <type_traits>

#include "dem_test_support.hpp"
#include "step_kernels.hpp"
#include "vector_units.hpp"

namespace laden::dem {
namespace {

using namespace testing;

struct PairSlots {
  std::vector<Vec3> history, force, cross;
  std::vector<std::uint8_t> touching;
};

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

enum class Path { scalar, sse2, avx2 };

PairSlots evaluate(Path path, const ContactModel& model, const Domain& domain, const ParticleStore& p,
                   const ContactPairList& built, const std::vector<double>& damping, double mu, double dt) {
  ContactPairList list = built;  // each path starts from the same stored springs
  const std::vector<double> wall_c(list.wall_index().size(), 0.0), wall_mu(domain.walls.size(), mu);
  const PeriodicBox box(domain);
  model.visit([&](const auto& normal, const auto&, const auto& tangential) {
    using N = std::decay_t<decltype(normal)>;
    using T = std::decay_t<decltype(tangential)>;
    const PairKernel<true, N, T> kernel(normal, tangential, box, mu, dt, list, damping, wall_c, domain.walls, wall_mu, p);
    const std::size_t pairs = list.pair_count();
    if (path == Path::scalar)
      for (std::size_t k = 0; k < pairs; ++k) kernel.pair(static_cast<std::uint32_t>(k));
    else if (path == Path::sse2)
      kernel.pairs_lanes2(0, pairs);
    else
      kernel.pairs_lanes4(0, pairs);
  });
  return {list.history(), list.pair_force(), list.pair_n_cross_ft(), list.touching()};
}

TEST(DemContactLanes, Sse2AndAvx2LanesGiveTheScalarBits) {
  const Domain domain = box({0, 0, 0}, {0.02, 0.02, 0.02}, "zlo", "xy");
  std::mt19937_64 random(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0), signed_unit(-1.0, 1.0);
  ParticleStore p;
  for (int s = 0; s < 600; ++s) {
    const Vec3 x{0.02 * unit(random), 0.02 * unit(random), 0.002 + 0.016 * unit(random)};
    const Vec3 v{signed_unit(random), signed_unit(random), signed_unit(random)};
    SphereSpec spec = sphere(x, 0.05 * v, 0.0008 + 0.0006 * unit(random), 1000.0 + 1500.0 * unit(random));
    spec.angular_velocity = Vec3{signed_unit(random), signed_unit(random), signed_unit(random)} * 20.0;
    p.add(spec);
  }
  ContactPairList list(domain, 0.0004);
  list.rebuild(p, false);
  ASSERT_GT(list.pair_count(), 1000u);
  // Stored springs of random length and direction, some far beyond the
  // Coulomb limit, and pairs marked touching whether or not they are.
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    list.history()[k] = Vec3{signed_unit(random), signed_unit(random), signed_unit(random)} * (2e-4 * unit(random));
    list.touching()[k] = unit(random) < 0.7 ? 1 : 0;
  }
  std::vector<double> damping(list.pair_count());
  for (auto& c : damping) c = 0.05 * unit(random);
  const ContactModel model = linear_model(2000.0, "restitution", 0.5, "linear_coulomb", 1e-5);
  const double mu = 0.5, dt = 1e-5;

  const PairSlots scalar = evaluate(Path::scalar, model, domain, p, list, damping, mu, dt);
  // Sliding contacts sit on the Coulomb limit |F_t| = mu |F_n| (F_n along the
  // contact normal, F_t the rest of the force); sticking ones below it.
  const PeriodicBox periodic(domain);
  std::size_t touching = 0, sliding = 0, sticking = 0;
  for (std::size_t k = 0; k < list.pair_count(); ++k) {
    if (!scalar.touching[k]) continue;
    ++touching;
    const Vec3 d = periodic.minimum_image(p.position[list.pair_owner()[k]] - p.position[list.partner()[k]]);
    const Vec3 n = d * (1.0 / norm(d));
    const double fn = dot(scalar.force[k], n);
    const double ft = norm(scalar.force[k] - fn * n), limit = mu * std::fabs(fn);
    if (std::fabs(ft - limit) <= 1e-9 * limit) ++sliding;
    else if (ft < 0.99 * limit) ++sticking;
  }
  ASSERT_GT(touching, 100u) << "the packing should hold many contacts";
  ASSERT_GT(sliding, 20u) << "some contacts should slide";
  ASSERT_GT(sticking, 20u) << "some contacts should stick";
  ASSERT_LT(touching, list.pair_count()) << "some listed pairs should be apart";

  const PairSlots sse2 = evaluate(Path::sse2, model, domain, p, list, damping, mu, dt);
  EXPECT_TRUE(same_bits(scalar.history, sse2.history));
  EXPECT_TRUE(same_bits(scalar.force, sse2.force));
  EXPECT_TRUE(same_bits(scalar.cross, sse2.cross));
  EXPECT_TRUE(same_bits(scalar.touching, sse2.touching));
  if (!dem_lanes_run(4, this_processor())) GTEST_SKIP() << "no AVX2 here: the SSE2 lanes were checked";
  const PairSlots avx2 = evaluate(Path::avx2, model, domain, p, list, damping, mu, dt);
  EXPECT_TRUE(same_bits(scalar.history, avx2.history));
  EXPECT_TRUE(same_bits(scalar.force, avx2.force));
  EXPECT_TRUE(same_bits(scalar.cross, avx2.cross));
  EXPECT_TRUE(same_bits(scalar.touching, avx2.touching));
}

}  // namespace
}  // namespace laden::dem
