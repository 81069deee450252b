// The sphere-sphere contact law of contact_laws.hpp evaluated for `width`
// contacts at once in SIMD lanes (GCC vector extensions), in two builds:
// lanes2, two lanes in SSE2 registers (the x86-64 baseline), and lanes4, four
// lanes in AVX2 registers, compiled for AVX2 (#pragma GCC target) and picked
// by SolverSettings::lanes (case.simd, core/simd_choice.hpp; PairKernel::run).
// Every lane performs exactly the IEEE operations of the scalar
// evaluate_contact / LinearCoulombTangential code, in the same order, and
// every branch of the scalar code becomes a per-lane select, so each lane
// gives the scalar result bit for bit (no contraction into FMA is possible on
// x86: neither the build nor the AVX2 target enables FMA), and the DEM's bits
// do not depend on the width. Without the x86 builds (LADEN_X86_LANES = 0)
// both widths are generic vector code; where the compiler's default target
// has FMA it may contract scalar and lane code differently, so there the
// widths agree to rounding only. What it buys: two or four contacts share one square root and
// one division instruction (sqrtpd, divpd), which the scalar loop spent much
// of its time waiting for, and a half or a quarter of the arithmetic
// instructions.
//
// The rarely taken branches (history rotation with a rescale, Coulomb
// sliding) are entered only when some lane needs them, so their square roots
// and divisions cost nothing in a steady bed.
#pragma once
#include "vector_units.hpp"
#if LADEN_X86_LANES
#include <immintrin.h>
#endif

#include <cstdint>
#include <type_traits>

#include "contact_laws.hpp"
#include "contact_laws_hertz.hpp"
#include "periodic_box.hpp"
#include "vec3.hpp"

#define LADEN_LANES_WIDTH 2
#define LADEN_LANES_NAMESPACE lanes2
#include "contact_lanes_body.hpp"
#undef LADEN_LANES_WIDTH
#undef LADEN_LANES_NAMESPACE

#if LADEN_X86_LANES
#pragma GCC push_options
#pragma GCC target("avx2")
#endif
#define LADEN_LANES_WIDTH 4
#define LADEN_LANES_NAMESPACE lanes4
#include "contact_lanes_body.hpp"
#undef LADEN_LANES_WIDTH
#undef LADEN_LANES_NAMESPACE
#if LADEN_X86_LANES
#pragma GCC pop_options
#endif

// The attribute of a function that runs the 4-lane build.
#if LADEN_X86_LANES
#define LADEN_DEM_LANES4_TARGET gnu::target("avx2")
#else
#define LADEN_DEM_LANES4_TARGET
#endif
