#include "vtk_pieces.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace laden::io {

std::string vtk_piece_name(const std::string& stem, int rank) { return fmt::format("{}_{}.vtp", stem, rank); }

void write_pvtp(const std::filesystem::path& file, const std::string& stem_name, int pieces,
                const std::vector<ScalarField>& scalars, const std::vector<VectorField>& vectors) {
  const auto temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"1.0\" header_type=\"UInt64\">\n"
           "<PPolyData GhostLevel=\"0\">\n<PPointData>\n";
    for (const auto& s : scalars) out << fmt::format("<PDataArray type=\"Float64\" Name=\"{}\"/>\n", s.name);
    for (const auto& v : vectors)
      out << fmt::format("<PDataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\"/>\n", v.name);
    out << "</PPointData>\n<PPoints>\n<PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n</PPoints>\n";
    for (int r = 0; r < pieces; ++r) out << fmt::format("<Piece Source=\"{}\"/>\n", vtk_piece_name(stem_name, r));
    out << "</PPolyData>\n</VTKFile>\n";
    if (!out) throw std::runtime_error("cannot write " + temporary);
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace laden::io
