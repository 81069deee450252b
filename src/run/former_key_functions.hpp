// Transitional, until the coupled driver replaces run/dem_simulation.cpp and
// run/sph_dem_simulation.cpp: the two key functions those files still call by
// their former names (from run::declare_dem_keys and run::declare_sph_dem_keys,
// which full_schema() no longer calls). Every key is declared in
// src/run/*_keys.cpp (case_keys.hpp). Delete this file, its .cpp, its include
// in simulation.hpp and run/coupling_keys.hpp together with those callers.
#pragma once
#include "case_keys.hpp"

namespace laden::dem {
// Former dem::declare_keys: run::declare_solids_keys.
void declare_keys(Schema& schema);
}  // namespace laden::dem

namespace laden::coupling {
// Former coupling::declare_coupling_keys: run::declare_coupling_keys.
void declare_coupling_keys(Schema& schema);
}  // namespace laden::coupling
