#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "checkpoint.hpp"
#include "csv_writer.hpp"
#include "errors.hpp"
#include "output_dir.hpp"
#include "vtk_writer.hpp"

namespace laden::io {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("laden_io_test_" + name);
  std::filesystem::remove_all(p);
  return p;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OutputDir, CreatesNothingUntilUsed) {
  const auto root = fresh_dir("lazy");
  OutputDir out(root);
  EXPECT_FALSE(std::filesystem::exists(root));
  out.log("hello", false);
  EXPECT_TRUE(std::filesystem::exists(root / "log.txt"));
}

TEST(Checkpoint, RoundTripsBitsExactly) {
  const auto root = fresh_dir("chk");
  OutputDir out(root);
  const std::vector<double> values{0.1, 1.0 / 3.0, -2.5e-300, 6.02e23};
  const std::vector<Vec3> points{{0.1, 0.2, 0.3}};
  {
    CheckpointWriter w(out.file("c.bin"));
    w.tag("dem");
    w.value(42.5);
    w.array(values);
    w.array(points);
    w.commit();
  }
  EXPECT_FALSE(std::filesystem::exists(root / "c.bin.tmp"));
  CheckpointReader r(root / "c.bin");
  r.tag("dem");
  EXPECT_EQ(r.value<double>(), 42.5);
  EXPECT_EQ(r.array<double>(), values);
  EXPECT_EQ(r.array<Vec3>(), points);
  r.tag("end");
}

TEST(Checkpoint, WrongSectionOrGarbageIsAnInputError) {
  const auto root = fresh_dir("chk2");
  OutputDir out(root);
  {
    CheckpointWriter w(out.file("c.bin"));
    w.tag("sph");
    w.commit();
  }
  CheckpointReader r(root / "c.bin");
  EXPECT_THROW(r.tag("dem"), InputError);
  std::ofstream(out.file("junk.bin")) << "not a checkpoint at all";
  EXPECT_THROW(CheckpointReader(root / "junk.bin"), InputError);
}

TEST(Csv, HeaderAndRows) {
  const auto root = fresh_dir("csv");
  OutputDir out(root);
  write_csv(out.file("p/u.csv"), {"y", "u"}, {{0.0, 0.5}, {1.0, 2.0}});
  EXPECT_EQ(read(root / "p/u.csv"), "y,u\n0,1\n0.5,2\n");
  CsvWriter w(out.file("s.csv"), {"t", "x"});
  const std::vector<double> bad{1.0};
  EXPECT_THROW(w.row(bad), std::logic_error);
}

TEST(Vtk, PolyDataAndCollectionAreWellFormed) {
  const auto root = fresh_dir("vtk");
  OutputDir out(root);
  write_vtp(out.file("vtk/p_0.vtp"), {{0, 0, 0}, {1, 2, 3}}, {{"radius", {0.1, 0.2}}}, {{"v", {{1, 0, 0}, {0, 1, 0}}}});
  const auto text = read(root / "vtk/p_0.vtp");
  EXPECT_NE(text.find("NumberOfPoints=\"2\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"radius\""), std::string::npos);
  EXPECT_NE(text.find("</VTKFile>"), std::string::npos);
  EXPECT_THROW(write_vtp(out.file("bad.vtp"), {{0, 0, 0}}, {{"r", {1, 2}}}, {}), std::logic_error);
  PvdCollection pvd(out.file("particles.pvd"));
  pvd.add(0.0, "vtk/p_0.vtp");
  pvd.add(0.5, "vtk/p_1.vtp");
  const auto coll = read(root / "particles.pvd");
  EXPECT_NE(coll.find("timestep=\"0.5\""), std::string::npos);
  write_vtr(out.file("grid.vtr"), {0, 1, 2}, {0, 1}, {0, 1}, {{"eps", {0.5, 1.0}}}, {});
  EXPECT_NE(read(root / "grid.vtr").find("WholeExtent=\"0 2 0 1 0 1\""), std::string::npos);
}

}  // namespace
}  // namespace laden::io
