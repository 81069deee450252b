// The sphere-sphere contact law of contact_laws.hpp evaluated for `width`
// contacts at once in SIMD lanes (GCC vector extensions), in two builds:
// lanes2, two lanes in SSE2 registers (the x86-64 baseline), and lanes4, four
// lanes in AVX2 registers, compiled for AVX2 (#pragma GCC target) and chosen
// at run time when the processor has it (PairKernel::run). Every lane performs exactly the
// IEEE operations of the scalar evaluate_contact / LinearCoulombTangential
// code, in the same order, and every branch of the scalar code becomes a
// per-lane select, so each lane gives the scalar result bit for bit (no
// contraction into FMA is possible: neither the build nor the AVX2 target
// enables FMA). What it buys: two or four contacts share one square root and
// one division instruction (sqrtpd, divpd), which the scalar loop spent much
// of its time waiting for, and a half or a quarter of the arithmetic
// instructions.
//
// The rarely taken branches (history rotation with a rescale, Coulomb
// sliding) are entered only when some lane needs them, so their square roots
// and divisions cost nothing in a steady bed.
#pragma once
#include <immintrin.h>

#include <cstdint>
#include <type_traits>

#include "contact_laws.hpp"
#include "periodic_box.hpp"
#include "vec3.hpp"

#define LADEN_LANES_WIDTH 2
#define LADEN_LANES_NAMESPACE lanes2
#include "contact_lanes_body.hpp"
#undef LADEN_LANES_WIDTH
#undef LADEN_LANES_NAMESPACE

#pragma GCC push_options
#pragma GCC target("avx2")
#define LADEN_LANES_WIDTH 4
#define LADEN_LANES_NAMESPACE lanes4
#include "contact_lanes_body.hpp"
#undef LADEN_LANES_WIDTH
#undef LADEN_LANES_NAMESPACE
#pragma GCC pop_options
