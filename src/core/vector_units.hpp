// The vector instruction sets the lane builds of the hot loops need
// (docs/architecture.md, "Vector lanes"), as this processor has them.
//
// LADEN_X86_LANES is 1 where the x86 builds are compiled: SSE2, AVX2 + FMA
// and AVX-512 intrinsics, #pragma GCC target, __builtin_cpu_supports. On
// other processors (or with LADEN_GENERIC_LANES defined, to try that path on
// x86) it is 0 and every lane width is one generic build of GCC vector
// extensions, with no instruction set of its own.
#pragma once

#if (defined(__x86_64__) || (defined(__i386__) && defined(__SSE2__))) && !defined(LADEN_GENERIC_LANES)
#define LADEN_X86_LANES 1
#else
#define LADEN_X86_LANES 0
#endif

namespace laden {

struct VectorUnits {
  bool x86 = false;       // the x86 builds are compiled in (LADEN_X86_LANES); SSE2 then always runs
  bool avx2_fma = false;  // AVX2 and FMA: the 4-lane builds
  bool avx512 = false;    // AVX-512 F, VL and DQ, with AVX2 and FMA: the 8-lane SPH build
};

// What this processor runs.
VectorUnits this_processor();

// True when a build of `lanes` lanes runs here: SPH pair loop and fluid-solid
// lanes 2, 4 or 8; DEM contact lanes 2 or 4. Without the x86 builds every
// width is generic and runs.
bool sph_lanes_run(int lanes, const VectorUnits& units);
bool dem_lanes_run(int lanes, const VectorUnits& units);

}  // namespace laden
