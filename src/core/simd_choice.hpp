// case.simd: which lane builds the vector loops run (docs/architecture.md,
// "Vector lanes"). The builds of one loop differ in rounding only, so the
// choice decides whether a run's bits depend on the processor:
//   portable  the 4-lane AVX2 + FMA builds: the same bits on every x86-64
//             processor with AVX2 and FMA, whatever wider units it has
//             (an input error on one without them: choose sse2 or native);
//   native    the widest builds this processor runs;
//   sse2, avx2, avx512   those builds (an input error where they do not run).
// Without the x86 builds (LADEN_X86_LANES = 0) portable and native both run
// the generic builds of the portable widths, and the x86 names are errors.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "config.hpp"
#include "vector_units.hpp"

namespace laden {

// Lane widths of each loop family.
struct LaneWidths {
  int sph = 4;  // SPH pair loop (sph/pair_lanes.hpp) and fluid-solid lanes (coupling/fluid_solid_lanes.hpp): 2, 4, 8
  int dem = 4;  // DEM contact lanes (dem/contact_lanes.hpp): 2 or 4
};

// The values of case.simd.
std::vector<std::string> simd_choices();
// The widths of `choice` on a processor with `units`; nullopt when it does not run there.
std::optional<LaneWidths> lane_widths(const std::string& choice, const VectorUnits& units);
// The choices that run on a processor with `units`, for messages: "\"portable\", \"native\", \"sse2\"".
std::string runnable_simd_choices(const VectorUnits& units);
// case.simd of the config on this processor; InputError (Config::fail) naming
// the key, the value and what this processor runs when it does not run here.
LaneWidths lane_widths_from_config(const Config& config);

}  // namespace laden
