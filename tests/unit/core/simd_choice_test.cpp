// case.simd (simd_choice.hpp): the lane widths each value stands for on
// processors with and without AVX2 + FMA and AVX-512 and on one without the
// x86 builds, the values that are input errors there, and the messages that
// name the key, the value and what the processor runs.
#include <gtest/gtest.h>

#include "config.hpp"
#include "errors.hpp"
#include "simd_choice.hpp"

namespace laden {
namespace {

constexpr VectorUnits sse2_only{true, false, false};
constexpr VectorUnits avx2_fma{true, true, false};
constexpr VectorUnits avx512{true, true, true};
constexpr VectorUnits generic{false, false, false};

void expect_widths(const std::string& choice, const VectorUnits& units, int sph, int dem) {
  SCOPED_TRACE(choice);
  const auto widths = lane_widths(choice, units);
  ASSERT_TRUE(widths.has_value());
  EXPECT_EQ(widths->sph, sph);
  EXPECT_EQ(widths->dem, dem);
}

TEST(SimdChoice, PortableIsTheFourLaneBuildWhateverWiderUnitsThereAre) {
  expect_widths("portable", avx2_fma, 4, 4);
  expect_widths("portable", avx512, 4, 4);
  EXPECT_FALSE(lane_widths("portable", sse2_only).has_value());
}

TEST(SimdChoice, NativeIsTheWidestBuildThatRuns) {
  expect_widths("native", sse2_only, 2, 2);
  expect_widths("native", avx2_fma, 4, 4);
  expect_widths("native", avx512, 8, 4);  // the DEM has no 8-lane build
}

TEST(SimdChoice, ANamedWidthRunsOnlyWhereItsUnitsAre) {
  expect_widths("sse2", sse2_only, 2, 2);
  expect_widths("sse2", avx512, 2, 2);
  expect_widths("avx2", avx2_fma, 4, 4);
  expect_widths("avx512", avx512, 8, 4);
  EXPECT_FALSE(lane_widths("avx2", sse2_only).has_value());
  EXPECT_FALSE(lane_widths("avx512", avx2_fma).has_value());
  EXPECT_FALSE(lane_widths("avx1024", avx512).has_value());
}

TEST(SimdChoice, WithoutTheX86BuildsPortableAndNativeAreTheGenericBuilds) {
  expect_widths("portable", generic, 4, 2);
  expect_widths("native", generic, 4, 2);
  for (const std::string name : {"sse2", "avx2", "avx512"}) EXPECT_FALSE(lane_widths(name, generic).has_value());
  EXPECT_EQ(runnable_simd_choices(generic), "\"portable\", \"native\"");
}

TEST(SimdChoice, TheRunnableChoicesAreListedForMessages) {
  EXPECT_EQ(runnable_simd_choices(sse2_only), "\"native\", \"sse2\"");
  EXPECT_EQ(runnable_simd_choices(avx2_fma), "\"portable\", \"native\", \"sse2\", \"avx2\"");
  EXPECT_EQ(runnable_simd_choices(avx512), "\"portable\", \"native\", \"sse2\", \"avx2\", \"avx512\"");
}

TEST(SimdChoice, TheWidthsOfEveryValueRunWhereTheyAreGiven) {
  for (const VectorUnits& units : {sse2_only, avx2_fma, avx512, generic})
    for (const auto& choice : simd_choices())
      if (const auto widths = lane_widths(choice, units)) {
        EXPECT_TRUE(sph_lanes_run(widths->sph, units)) << choice;
        EXPECT_TRUE(dem_lanes_run(widths->dem, units)) << choice;
      }
}

Schema simd_schema() {
  Schema s;
  s.string("case.simd", "portable", "lanes").one_of(simd_choices());
  return s;
}

std::string message_of(const std::string& value) {
  try {
    lane_widths_from_config(Config::parse("", "case.toml", {"case.simd=" + value}, simd_schema()));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SimdChoice, AnUnknownValueIsAnInputErrorNamingTheKey) {
  const std::string message = message_of("avx1024");
  EXPECT_NE(message.find("case.simd"), std::string::npos) << message;
  EXPECT_NE(message.find("avx1024"), std::string::npos) << message;
  EXPECT_NE(message.find("\"portable\""), std::string::npos) << message;
}

// On this processor: what it runs is accepted, the widths beyond it are input
// errors that name the key, the value and the choices that do run.
TEST(SimdChoice, ThisProcessorAcceptsWhatItRunsAndNamesItOtherwise) {
  const VectorUnits here = this_processor();
  EXPECT_EQ(message_of("native"), "");
  for (const auto& choice : simd_choices()) {
    SCOPED_TRACE(choice);
    const std::string message = message_of(choice);
    if (lane_widths(choice, here)) {
      EXPECT_EQ(message, "");
      continue;
    }
    EXPECT_NE(message.find("key 'case.simd' = \"" + choice + "\""), std::string::npos) << message;
    EXPECT_NE(message.find(runnable_simd_choices(here)), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace laden
