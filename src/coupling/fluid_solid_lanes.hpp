// Kernel weights W_ai of one point's fluid-solid partners in SIMD lanes, for
// the loops of the SPH coupling (eq:fluid-fraction, the sampling of the
// fluid at the solids): distance under the minimum image, square root and
// kernel, eight, four or two pairs at a time (AVX-512, AVX2 or SSE2: the
// builds of sph/pair_lanes.hpp, picked by CouplingSettings::lanes from
// case.simd; generic vector code without the x86 builds).
#pragma once
#include <cstddef>
#include <cstdint>

#include "domain.hpp"
#include "pair_lanes.hpp"
#include "vec3.hpp"

namespace laden::coupling {
// The sums of the sampling at one solid (sample_sums).
struct SampleSums {
  double weight = 0.0, fraction = 0.0;
  Vec3 velocity;
};
}  // namespace laden::coupling

#define LADEN_SPH_LANES_WIDTH 2
#define LADEN_SPH_LANES_NAMESPACE lanes2
#include "fluid_solid_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE

#if LADEN_X86_LANES
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif
#define LADEN_SPH_LANES_WIDTH 4
#define LADEN_SPH_LANES_NAMESPACE lanes4
#include "fluid_solid_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE
#if LADEN_X86_LANES
#pragma GCC pop_options

#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq,avx2,fma")
#endif
#define LADEN_SPH_LANES_WIDTH 8
#define LADEN_SPH_LANES_NAMESPACE lanes8
#include "fluid_solid_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE
#if LADEN_X86_LANES
#pragma GCC pop_options
#endif

namespace laden::coupling {

inline sph::PeriodicImages periodic_images(const Domain& domain) {
  sph::PeriodicImages images;
  for (int axis = 0; axis < 3; ++axis) images.set(axis, domain.periodic[axis], domain.hi[axis] - domain.lo[axis]);
  return images;
}

// In the build of `lanes` lanes (2, 4 or 8, one this processor runs).
template <class K>
void kernel_weights(int lanes, const K& kernel, const Vec3& x, const Vec3* points, const std::uint32_t* index,
                    std::size_t m, const sph::PeriodicImages& images, double* w) {
  if (lanes == 8)
    lanes8::kernel_weights(kernel, x, points, index, m, images, w);
  else if (lanes == 4)
    lanes4::kernel_weights(kernel, x, points, index, m, images, w);
  else
    lanes2::kernel_weights(kernel, x, points, index, m, images, w);
}

// In the build of `lanes` lanes.
template <class K>
SampleSums sample_sums(int lanes, const K& kernel, const Vec3& x, const Vec3* points, const std::uint32_t* index,
                       std::size_t m, const sph::PeriodicImages& images, const double* volume, const double* eps,
                       const Vec3* velocity, double* stored) {
  if (lanes == 8) return lanes8::sample_sums(kernel, x, points, index, m, images, volume, eps, velocity, stored);
  if (lanes == 4) return lanes4::sample_sums(kernel, x, points, index, m, images, volume, eps, velocity, stored);
  return lanes2::sample_sums(kernel, x, points, index, m, images, volume, eps, velocity, stored);
}

}  // namespace laden::coupling
