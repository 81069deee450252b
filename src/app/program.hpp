// What the laden program knows: every module's keys and every fluid method.
#pragma once
#include "schema.hpp"
#include "simulation.hpp"

namespace laden::app {

Schema full_schema();
run::SimulationRegistry full_registry();

}  // namespace laden::app
