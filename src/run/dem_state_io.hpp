// The DEM's state as the run sees it: its checkpoint section, its VTK frame,
// and the bed statistics of series.csv and summary.json of a DEM-only run
// (fluid.method = "none"). Used by the coupled simulation for every method.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "communicator.hpp"
#include "dem_solver.hpp"
#include "simulation.hpp"
#include "vtk_format.hpp"

namespace laden::run {

// Checkpoint of a DEM solver. load throws InputError when the checkpoint's
// sphere count differs from the case (a pouring case's checkpoint may hold
// more: the spheres poured so far).
void save_dem_state(io::CheckpointWriter& out, const dem::DemSolver& solver);
void load_dem_state(io::CheckpointReader& in, dem::DemSolver& solver);
// A decomposed run's DEM state as one record that does not depend on the
// rank count: time, steps, every sphere's arrays by id (`spheres`:
// gather_by_id's) and the contact histories by id. Collective (the
// histories are gathered); rank 0's writer holds the state. load reads it
// on every rank, at any rank count: InputError when it does not hang
// together.
void save_gathered_dem_state(io::CheckpointWriter& out, const dem::DemSolver& solver, const dem::ParticleStore& spheres);
void load_gathered_dem_state(io::CheckpointReader& in, dem::DemSolver& solver);

// The spheres as a CSV that [[solids.file]] reads back (sphere_file.hpp):
// id,x,y,z,d,vx,vy,vz,density, by id, every number with 17 significant
// digits so positions and diameters read back bit for bit. Every run with
// spheres writes its last state as spheres_final.csv.
void write_spheres_csv(const std::filesystem::path& file, const dem::ParticleStore& spheres);

// VTK frame of the spheres: radius, id, clump, fixed, velocity, angular velocity, force.
// comm: over MPI ranks, each rank's own spheres as its piece (point_frame.hpp).
FrameFile write_dem_frame(io::OutputDir& out, int frame, const dem::ParticleStore& spheres, io::VtkFormat format,
                          const parallel::Communicator* comm = nullptr);

// A DEM-only run's series.csv (energies, speeds, contacts, bed heights) and results.
std::vector<std::string> dem_series_columns();
// spheres: the solver's, or all of them gathered (a decomposed run).
std::vector<double> dem_series_values(const dem::DemSolver& solver, const dem::ParticleStore& spheres);
void dem_results(const dem::DemSolver& solver, const dem::ParticleStore& spheres, nlohmann::json& results);

}  // namespace laden::run
