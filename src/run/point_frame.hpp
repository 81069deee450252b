// One VTK frame of particles: vtk/<collection>_<frame>.vtp on one rank; over
// MPI ranks each rank writes its own particles as a piece in the run's folder
// and rank 0 the .pvtp that lists them (io/vtk_pieces.hpp), which the .pvd
// references, so ParaView opens one data set and no rank gathers the others'
// particles for a frame.
#pragma once
#include <string>
#include <vector>

#include "communicator.hpp"
#include "output_dir.hpp"
#include "simulation.hpp"
#include "vtk_writer.hpp"

namespace laden::run {

// comm: the ranks of a decomposed run, or nullptr (one rank).
FrameFile write_point_frame(io::OutputDir& out, const std::string& collection, int frame,
                            const parallel::Communicator* comm, const std::vector<Vec3>& points,
                            const std::vector<io::ScalarField>& scalars, const std::vector<io::VectorField>& vectors,
                            io::VtkFormat format);

}  // namespace laden::run
