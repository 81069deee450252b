#include "point_frame.hpp"

#include <fmt/format.h>

#include "vtk_pieces.hpp"

namespace laden::run {

FrameFile write_point_frame(io::OutputDir& out, const std::string& collection, int frame,
                            const parallel::Communicator* comm, const std::vector<Vec3>& points,
                            const std::vector<io::ScalarField>& scalars, const std::vector<io::VectorField>& vectors,
                            io::VtkFormat format) {
  const std::string name = fmt::format("{}_{:06d}", collection, frame);
  if (!comm || !comm->distributed()) {
    const std::string file = "vtk/" + name + ".vtp";
    io::write_vtp(out.file(file), points, scalars, vectors, format);
    return {collection, file};
  }
  io::write_vtp(out.shared_file("vtk/" + io::vtk_piece_name(name, comm->rank())), points, scalars, vectors, format);
  const std::string file = "vtk/" + name + ".pvtp";
  if (comm->rank() == 0) io::write_pvtp(out.file(file), name, comm->size(), scalars, vectors);
  return {collection, file};
}

}  // namespace laden::run
