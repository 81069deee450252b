// Every key of a case file is declared here, in src/run, one function per
// section of the file (each in its own *_keys.cpp); program.cpp's
// full_schema() calls them in this order, which is the order of
// `laden help keys` and of the resolved case. The modules only read values
// from the validated Config (domain_from_config, dem::setup_from_config,
// coupling::coupling_settings_from_config, run's sph and fvm setups).
#pragma once
#include "schema.hpp"

namespace laden::run {

// case.* (name, duration, output intervals) and the physics of the fluid,
// fluid.*, shared by both fluid methods (case_keys.cpp).
void declare_case_keys(Schema& schema);
// The container: case.dimension, domain.* and the [[walls]] array (domain_keys.cpp).
void declare_domain_keys(Schema& schema);
// The solid phase, solids.* (particles, generators, gravity), and the DEM
// method, dem.* (contact model, time step, contact pair list) (solids_keys.cpp).
void declare_solids_keys(Schema& schema);
// sph.*: method parameters, fill boxes, cylinders, settling, guards (sph_keys.cpp);
// required ones are checked when the method is built.
void declare_sph_keys(Schema& schema);
// fvm.*: grid, time step, schemes, linear solvers, porosity mapping, porous
// zone (fvm_keys.cpp).
void declare_fvm_keys(Schema& schema);
// coupling.drag and coupling.* (mode, wall correction, release, kernel, fill)
// (coupling_keys.cpp).
void declare_coupling_keys(Schema& schema);
// parallel.*: the rank grid of an MPI run (parallel_keys.cpp).
void declare_parallel_keys(Schema& schema);
// The case analyses: sph.analysis.* and coupling.analysis.* (analysis_keys.cpp).
void declare_sph_analysis_keys(Schema& schema);
void declare_coupled_analysis_keys(Schema& schema);

}  // namespace laden::run
