// The fluid pair loop with the pair terms evaluated in SIMD lanes (GCC
// vector extensions), in two builds: lanes2, two lanes in SSE2 registers (the
// x86-64 baseline), and lanes4, four lanes in AVX2 registers with fused
// multiply-add, compiled for that target (#pragma GCC target) and chosen at
// run time when the processor has both (rate_evaluator.cpp). Per pack of four
// pairs the partners' eight fields come in with two loads per pair and two
// 4 x 4 transposes, and the partners' rates go back with one transpose and
// one load-add-store per pair. The two builds differ in rounding only (FMA,
// and the order in which a particle's pair terms are summed).
#pragma once
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

#include "pair_loop_context.hpp"
#include "pair_terms.hpp"
#include "vec3.hpp"

namespace laden::sph {

// Minimum image per axis without a branch, as Domain::minimum_image does it:
// subtract `length` above `half`, add it below -half; half = infinity on an
// axis that is not periodic.
struct PeriodicImages {
  double half[3] = {__builtin_inf(), __builtin_inf(), __builtin_inf()};
  double length[3] = {0.0, 0.0, 0.0};
  void set(int axis, bool periodic, double axis_length) {
    half[axis] = periodic ? 0.5 * axis_length : __builtin_inf();
    length[axis] = periodic ? axis_length : 0.0;
  }
};

// True when the AVX2 + FMA builds can run here.
inline bool has_avx2_fma() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
// True when the AVX-512 build can run here.
inline bool has_avx512() {
  return has_avx2_fma() && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
         __builtin_cpu_supports("avx512dq");
}
// The widest build that runs here, or `asked` (2, 4 or 8) when it runs too; 0 asks for the widest.
inline int lane_width(int asked) {
  const int widest = has_avx512() ? 8 : has_avx2_fma() ? 4 : 2;
  return asked >= 2 && asked <= widest ? asked : widest;
}

}  // namespace laden::sph

#define LADEN_SPH_LANES_WIDTH 2
#define LADEN_SPH_LANES_NAMESPACE lanes2
#include "pair_lanes_pack.hpp"
#include "pair_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE

#define LADEN_SPH_LANES_WIDTH 4
#define LADEN_SPH_LANES_NAMESPACE lanes4
#include "pair_lanes_pack.hpp"
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#include "pair_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE
#pragma GCC pop_options

#define LADEN_SPH_LANES_WIDTH 8
#define LADEN_SPH_LANES_NAMESPACE lanes8
#include "pair_lanes_pack.hpp"
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq,avx2,fma")
#include "pair_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE
#pragma GCC pop_options
