#include "simd_choice.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace laden {

namespace {

// The builds a name stands for on x86, before asking whether they run.
std::optional<LaneWidths> x86_widths(const std::string& choice, const VectorUnits& units) {
  if (choice == "portable" || choice == "avx2") return LaneWidths{4, 4};
  if (choice == "sse2") return LaneWidths{2, 2};
  if (choice == "avx512") return LaneWidths{8, 4};  // the DEM has no 8-lane build
  if (choice == "native")
    return units.avx512 ? LaneWidths{8, 4} : units.avx2_fma ? LaneWidths{4, 4} : LaneWidths{2, 2};
  return std::nullopt;
}

}  // namespace

std::vector<std::string> simd_choices() { return {"portable", "native", "sse2", "avx2", "avx512"}; }

std::optional<LaneWidths> lane_widths(const std::string& choice, const VectorUnits& units) {
  if (!units.x86) {
    if (choice == "portable" || choice == "native") return LaneWidths{4, 2};  // generic builds
    return std::nullopt;
  }
  const auto widths = x86_widths(choice, units);
  if (!widths || !sph_lanes_run(widths->sph, units) || !dem_lanes_run(widths->dem, units)) return std::nullopt;
  return widths;
}

std::string runnable_simd_choices(const VectorUnits& units) {
  std::string list;
  for (const auto& choice : simd_choices())
    if (lane_widths(choice, units)) list += (list.empty() ? "\"" : ", \"") + choice + "\"";
  return list;
}

LaneWidths lane_widths_from_config(const Config& config) {
  const VectorUnits units = this_processor();
  const std::string& choice = config.string("case.simd");
  const auto known = simd_choices();
  if (std::find(known.begin(), known.end(), choice) == known.end())
    config.fail("case.simd", fmt::format("one of \"{}\" (this processor runs {})", fmt::join(known, "\", \""),
                                         runnable_simd_choices(units)));
  if (const auto widths = lane_widths(choice, units)) return *widths;
  if (!units.x86)
    config.fail("case.simd", fmt::format("one of {}: this processor is not x86 and runs the generic lane builds only",
                                         runnable_simd_choices(units)));
  if (choice == "portable")
    config.fail("case.simd", fmt::format("one of {}: \"portable\" runs the AVX2 + FMA builds, which this processor "
                                         "lacks (its results then differ from the portable ones in rounding)",
                                         runnable_simd_choices(units)));
  config.fail("case.simd", fmt::format("one of {}: this processor does not run the {} builds",
                                       runnable_simd_choices(units), choice));
}

}  // namespace laden
