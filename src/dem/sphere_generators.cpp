#include "sphere_generators.hpp"

#include <random>

namespace laden::dem {

namespace {

// Uniform in [-1, 1) from the raw 64-bit engine output: the same numbers on
// every standard library (std distributions are implementation-defined).
double symmetric_unit(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

}  // namespace

void add_block(ParticleStore& particles, const BlockSpec& b) {
  std::mt19937_64 engine(b.seed);
  const Vec3 gap = b.spacing - Vec3{2.0 * b.radius, 2.0 * b.radius, 2.0 * b.radius};
  for (int k = 0; k < b.counts[2]; ++k)
    for (int j = 0; j < b.counts[1]; ++j)
      for (int i = 0; i < b.counts[0]; ++i) {
        SphereSpec s;
        s.position = b.origin + Vec3{i * b.spacing.x, j * b.spacing.y, k * b.spacing.z};
        if (b.jitter > 0.0)
          for (int a = 0; a < 3; ++a) s.position[a] += 0.5 * b.jitter * std::max(gap[a], 0.0) * symmetric_unit(engine);
        s.velocity = b.velocity;
        s.angular_velocity = b.angular_velocity;
        s.radius = b.radius;
        s.density = b.density;
        s.fixed = b.fixed;
        s.clump = b.clump;
        particles.add(s);
      }
}

}  // namespace laden::dem
