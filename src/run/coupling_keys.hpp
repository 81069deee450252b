// Transitional: the former name of src/coupling/coupling_settings.hpp, kept
// for run/sph_dem_simulation.cpp and run/fvm_dem_simulation.cpp, which still
// include it; delete it with them (see former_key_functions.hpp).
#pragma once
#include "coupling_settings.hpp"
