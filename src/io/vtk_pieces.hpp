// A point cloud written in pieces, one per MPI rank, as ParaView's own
// parallel writer lays them out: each rank writes <stem>_<rank>.vtp (write_vtp)
// and one rank the .pvtp beside them that lists the pieces and their arrays,
// so ParaView (and VTK's vtkXMLPPolyDataReader) opens the frame as one data
// set and no rank gathers the others' particles.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "vtk_writer.hpp"

namespace laden::io {

// The piece of rank `rank` of the frame <stem>.pvtp (a path without extension).
std::string vtk_piece_name(const std::string& stem, int rank);

// The .pvtp of `pieces` ranks' pieces of stem (file = stem + ".pvtp"), with
// the arrays of the pieces: the scalars' and vectors' names, all Float64.
void write_pvtp(const std::filesystem::path& file, const std::string& stem_name, int pieces,
                const std::vector<ScalarField>& scalars, const std::vector<VectorField>& vectors);

}  // namespace laden::io
