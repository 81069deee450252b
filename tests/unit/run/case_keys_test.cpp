// The case keys declared in src/run: the drag law's default names a law of
// the coupling's registry, and every section the program validates against
// comes from full_schema().
#include <gtest/gtest.h>

#include "case_keys.hpp"
#include "drag_law.hpp"
#include "program.hpp"

namespace laden::run {
namespace {

TEST(CaseKeys, DragDefaultAndChoicesAreLawsOfTheRegistry) {
  Schema schema;
  declare_coupling_keys(schema);
  const Config config = Config::parse("", "test", {}, schema);
  const coupling::DragLawRegistry registry = coupling::make_drag_law_registry();
  EXPECT_EQ(registry.make(config.string("coupling.drag"), config)->name(), "di_felice");
  const KeySpec* drag = schema.find("coupling.drag");
  ASSERT_NE(drag, nullptr);
  EXPECT_EQ(drag->choices, registry.names());
}

TEST(CaseKeys, FullSchemaHoldsEverySection) {
  const Schema schema = full_schema();
  for (const char* key : {"case.end_time", "fluid.density", "case.dimension", "walls[].friction", "solids.diameter",
                          "dem.friction", "sph.spacing", "sph.analysis.kind", "fvm.cells", "coupling.drag",
                          "coupling.mode", "coupling.analysis.kind"})
    EXPECT_NE(schema.find(key), nullptr) << key;
}

}  // namespace
}  // namespace laden::run
