#include "vtk_writer.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace laden::io {

namespace {

std::ofstream open_file(const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  return out;
}

void write_scalars(std::ofstream& out, const std::vector<ScalarField>& fields, std::size_t expected) {
  for (const auto& f : fields) {
    if (f.values.size() != expected) throw std::logic_error("VTK field '" + f.name + "' has the wrong size");
    out << fmt::format("<DataArray type=\"Float64\" Name=\"{}\" format=\"ascii\">\n", f.name);
    std::string line;
    for (double v : f.values) line += fmt::format("{:.9g} ", v);
    out << line << "\n</DataArray>\n";
  }
}

void write_vectors(std::ofstream& out, const std::vector<VectorField>& fields, std::size_t expected) {
  for (const auto& f : fields) {
    if (f.values.size() != expected) throw std::logic_error("VTK field '" + f.name + "' has the wrong size");
    out << fmt::format("<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"3\" format=\"ascii\">\n",
                       f.name);
    std::string line;
    for (const auto& v : f.values) line += fmt::format("{:.9g} {:.9g} {:.9g} ", v.x, v.y, v.z);
    out << line << "\n</DataArray>\n";
  }
}

}  // namespace

void write_vtp(const std::filesystem::path& file, const std::vector<Vec3>& points,
               const std::vector<ScalarField>& scalars, const std::vector<VectorField>& vectors) {
  auto out = open_file(file);
  const std::size_t n = points.size();
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n<PolyData>\n";
  out << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n", n, n);
  out << "<PointData>\n";
  write_scalars(out, scalars, n);
  write_vectors(out, vectors, n);
  out << "</PointData>\n<Points>\n"
         "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  std::string line;
  for (const auto& p : points) line += fmt::format("{:.9g} {:.9g} {:.9g} ", p.x, p.y, p.z);
  out << line << "\n</DataArray>\n</Points>\n<Verts>\n";
  out << "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  line.clear();
  for (std::size_t i = 0; i < n; ++i) line += fmt::format("{} ", i);
  out << line << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  line.clear();
  for (std::size_t i = 0; i < n; ++i) line += fmt::format("{} ", i + 1);
  out << line << "\n</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void write_vtr(const std::filesystem::path& file, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& z, const std::vector<ScalarField>& cell_scalars,
               const std::vector<VectorField>& cell_vectors) {
  if (x.size() < 2 || y.size() < 2 || z.size() < 2) throw std::logic_error("VTK grid needs two faces per axis");
  auto out = open_file(file);
  const std::size_t cells = (x.size() - 1) * (y.size() - 1) * (z.size() - 1);
  const auto extent = fmt::format("0 {} 0 {} 0 {}", x.size() - 1, y.size() - 1, z.size() - 1);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"RectilinearGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
  out << fmt::format("<RectilinearGrid WholeExtent=\"{}\">\n<Piece Extent=\"{}\">\n<CellData>\n", extent, extent);
  write_scalars(out, cell_scalars, cells);
  write_vectors(out, cell_vectors, cells);
  out << "</CellData>\n<Coordinates>\n";
  for (const auto* axis : {&x, &y, &z}) {
    out << "<DataArray type=\"Float64\" format=\"ascii\">\n";
    std::string line;
    for (double v : *axis) line += fmt::format("{:.9g} ", v);
    out << line << "\n</DataArray>\n";
  }
  out << "</Coordinates>\n</Piece>\n</RectilinearGrid>\n</VTKFile>\n";
}

void PvdCollection::add(double time, const std::string& relative_file) {
  entries_.emplace_back(time, relative_file);
  const auto temporary = file_.string() + ".tmp";
  {
    auto out = open_file(temporary);
    out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    for (const auto& [t, f] : entries_)
      out << fmt::format("<DataSet timestep=\"{:.9g}\" part=\"0\" file=\"{}\"/>\n", t, f);
    out << "</Collection>\n</VTKFile>\n";
  }
  std::filesystem::rename(temporary, file_);
}

}  // namespace laden::io
