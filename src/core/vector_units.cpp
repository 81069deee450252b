#include "vector_units.hpp"

namespace laden {

VectorUnits this_processor() {
  VectorUnits units;
#if LADEN_X86_LANES
  units.x86 = true;
  units.avx2_fma = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  units.avx512 = units.avx2_fma && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                 __builtin_cpu_supports("avx512dq");
#endif
  return units;
}

bool sph_lanes_run(int lanes, const VectorUnits& units) {
  if (lanes != 2 && lanes != 4 && lanes != 8) return false;
  if (!units.x86) return true;
  return lanes == 2 || (lanes == 4 && units.avx2_fma) || (lanes == 8 && units.avx512);
}

bool dem_lanes_run(int lanes, const VectorUnits& units) {
  if (lanes != 2 && lanes != 4) return false;
  return !units.x86 || lanes == 2 || units.avx2_fma;
}

}  // namespace laden
