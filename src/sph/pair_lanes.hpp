// The fluid pair loop with the pair terms evaluated in SIMD lanes (GCC
// vector extensions), in three builds: lanes2, two lanes in SSE2 registers
// (the x86-64 baseline), lanes4, four lanes in AVX2 registers with fused
// multiply-add, and lanes8, eight lanes in AVX-512 registers, each compiled
// for its target (#pragma GCC target) and picked by RateParameters::lanes
// (case.simd, core/simd_choice.hpp). Per pack of four pairs the partners'
// eight fields come in with two loads per pair and two 4 x 4 transposes, and
// the partners' rates go back with one transpose and one load-add-store per
// pair. The builds differ in rounding only (FMA, and the order in which a
// particle's pair terms are summed). Without the x86 builds
// (LADEN_X86_LANES = 0, core/vector_units.hpp) the three widths are generic
// vector code for the compiler's default target.
#pragma once
#include "vector_units.hpp"
#if LADEN_X86_LANES
#include <immintrin.h>
#endif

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
#if LADEN_X86_LANES
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif
#include "pair_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE
#if LADEN_X86_LANES
#pragma GCC pop_options
#endif

#define LADEN_SPH_LANES_WIDTH 8
#define LADEN_SPH_LANES_NAMESPACE lanes8
#include "pair_lanes_pack.hpp"
#if LADEN_X86_LANES
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx512dq,avx2,fma")
#endif
#include "pair_lanes_body.hpp"
#undef LADEN_SPH_LANES_WIDTH
#undef LADEN_SPH_LANES_NAMESPACE
#if LADEN_X86_LANES
#pragma GCC pop_options
#endif
