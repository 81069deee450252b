// What the laden program knows: every case key (case_keys.hpp) and every fluid method.
#pragma once
#include "schema.hpp"
#include "simulation.hpp"

namespace laden::run {

Schema full_schema();
SimulationRegistry full_registry();

}  // namespace laden::run
