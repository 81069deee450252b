// The wall_force monitor: a column of spheres at rest on a DEM-only plate
// puts its whole weight on the plate, worked out by hand: N m g with
// m = rho_s (pi d^3 / 6), the DEM alone (no fluid, so g' = g), pointing down
// (the force on the plate from the spheres), the normal load N m g, one
// sphere touching; the box floor below the plate and the side walls carry
// nothing. Bad wall names are InputErrors naming monitors[i].walls.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "monitor_set.hpp"
#include "monitor_test_support.hpp"
#include "program.hpp"

namespace laden::run {
namespace {

using testing::fresh_folder;
using testing::input_error_of;

constexpr int column = 5;
constexpr double d = 0.002, rho_s = 2500.0, g = 9.81, plate_z = 0.01;

// A 20 mm x 20 mm x 50 mm box (free-slip faces), the plate at z = 10 mm, a
// column of spheres 0.05 mm apart above it; then `monitors`.
std::string column_case(const std::string& monitors) {
  std::ostringstream s;
  s << "[case]\nend_time = 0.6\nseries_interval = 0.1\n"
       "[domain]\nlo = [0.0, 0.0, 0.0]\nhi = [0.02, 0.02, 0.05]\nwalls = \"free-slip\"\n"
       "[[walls]]\nname = \"plate\"\npoint = [0.0, 0.0, " << plate_z << "]\nnormal = [0.0, 0.0, 1.0]\nfluid = \"none\"\n"
       "[fluid]\nmethod = \"none\"\n"
       "[solids]\ndiameter = " << d << "\ndensity = " << rho_s << "\ngravity = [0.0, 0.0, " << -g << "]\n";
  for (int k = 0; k < column; ++k)
    s << "[[solids.spheres]]\nposition = [0.01, 0.01, " << plate_z + 0.5 * d + 0.05e-3 + k * (d + 0.05e-3) << "]\n";
  s << "[dem]\nkn = 100.0\ndamping_model = \"restitution\"\nrestitution = 0.3\nfriction = 0.3\n"
       "time_step_fraction = 0.05\n"
    << monitors;
  return s.str();
}

const std::string wall_monitors =
    "[[monitors]]\nname = \"plate\"\nkind = \"wall_force\"\nwalls = [\"plate\"]\n"
    "[[monitors]]\nname = \"below\"\nkind = \"wall_force\"\nwalls = [\"zlo\", \"xlo\", \"xhi\", \"ylo\", \"yhi\"]\n";

std::vector<std::vector<double>> csv_rows(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(MonitorWallForce, RestingColumnPutsItsWeightOnThePlate) {
  const Config config = Config::parse(column_case(wall_monitors), "case.toml", {}, full_schema());
  const Domain domain = domain_from_config(config);
  const auto folder = fresh_folder("wall_force");
  io::OutputDir out(folder);
  auto sim = full_registry().make("none", config, domain, out);
  MonitorSet set(config, domain, out, "none");
  while (sim->time() < sim->end_time() - 1e-12) {
    sim->advance();
    if (set.due(sim->time())) {
      const auto loads = sim->wall_loads();
      ASSERT_TRUE(loads.has_value());
      set.observe(sim->time(), nullptr, sim->solid_particles(), &*loads);
    }
  }
  set.flush();
  // By hand: the column's weight, N rho_s (pi d^3 / 6) g = 5 x 1.0472e-5 kg x 9.81 = 5.1365e-4 N.
  const double weight = column * rho_s * std::numbers::pi * d * d * d / 6.0 * g;
  const auto plate = csv_rows(folder / "monitors" / "plate.csv");
  const auto below = csv_rows(folder / "monitors" / "below.csv");
  ASSERT_GE(plate.size(), 6u);
  const auto& last = plate.back();  // t, fx, fy, fz, normal, contacts
  EXPECT_NEAR(last[0], 0.6, 1e-9);
  // At rest: the contact's damping has stopped the column (restitution 0.3,
  // contact time ~ pi sqrt(m / kn) = 1 ms, against 0.6 s).
  EXPECT_NEAR(last[3], -weight, 1e-3 * weight);
  EXPECT_NEAR(last[4], weight, 1e-3 * weight);
  EXPECT_NEAR(last[1], 0.0, 1e-9 * weight);
  EXPECT_NEAR(last[2], 0.0, 1e-9 * weight);
  EXPECT_EQ(last[5], 1.0);  // only the bottom sphere touches the plate
  // The first row, after the first step: the bottom sphere has not landed
  // yet (it falls 0.05 mm: 3 ms), so the plate carries nothing.
  EXPECT_LT(plate.front()[0], 1e-3);
  EXPECT_EQ(plate.front()[3], 0.0);
  EXPECT_EQ(plate.front()[5], 0.0);
  for (const auto& row : below) {
    for (int c = 1; c <= 5; ++c) EXPECT_EQ(row[c], 0.0) << "t = " << row[0];
  }
}

TEST(MonitorWallForce, WallNamesAreChecked) {
  const auto error_of = [](const std::string& monitors) {
    return input_error_of([&] {
      const Config config = Config::parse(column_case(monitors), "case.toml", {}, full_schema());
      const Domain domain = domain_from_config(config);
      io::OutputDir out(fresh_folder("wall_force_unused"));
      MonitorSet set(config, domain, out, "none");
    });
  };
  const auto unknown = error_of("[[monitors]]\nname = \"a\"\nkind = \"wall_force\"\nwalls = [\"distributor\"]\n");
  EXPECT_NE(unknown.find("'monitors[0].walls'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("\"distributor\" is none"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("xlo, xhi, ylo, yhi, zlo, zhi, plate"), std::string::npos) << unknown;
  const auto twice = error_of("[[monitors]]\nname = \"a\"\nkind = \"wall_force\"\nwalls = [\"zlo\", \"zlo\"]\n");
  EXPECT_NE(twice.find("given twice"), std::string::npos) << twice;
  const auto missing = error_of("[[monitors]]\nname = \"a\"\nkind = \"wall_force\"\n");
  EXPECT_NE(missing.find("'monitors[0].walls' is not set"), std::string::npos) << missing;
  const auto misplaced = error_of("[[monitors]]\nname = \"a\"\nkind = \"energy\"\nwalls = [\"zlo\"]\n");
  EXPECT_NE(misplaced.find("'monitors[0].walls'"), std::string::npos) << misplaced;
}

}  // namespace
}  // namespace laden::run
