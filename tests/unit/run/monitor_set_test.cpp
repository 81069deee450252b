// The MonitorSet driven by hand: input errors that name monitors[i].<key>,
// the rows and their times in monitors/<name>.csv, last values and trapezoid
// time means in the results, and a save/load restart that ends with the same
// results and the same later rows.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fvm_fluid_fields.hpp"
#include "monitor_set.hpp"
#include "monitor_test_support.hpp"

namespace laden::run {
namespace {

using testing::fresh_folder;
using testing::input_error_of;
using testing::monitor_case;

std::string error_of_case(const std::string& method, const std::string& extra) {
  return input_error_of([&] {
    const Config config = monitor_case(method, extra);
    const Domain domain = domain_from_config(config);
    io::OutputDir out(fresh_folder("unused"));
    MonitorSet set(config, domain, out, method);
  });
}

void expect_contains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

const std::string one_sphere = "[[solids.spheres]]\nposition = [0.5, 0.5, 0.5]\n";

TEST(MonitorSet, ProbeWithoutFluidNamesTheKey) {
  const auto m = error_of_case("none", one_sphere + "[[monitors]]\nname = \"a\"\nkind = \"energy\"\n"
                                                    "[[monitors]]\nname = \"b\"\nkind = \"probe\"\npoints = [[0.5, 0.5, 0.5]]\n");
  expect_contains(m, "key 'monitors[1].kind' = \"probe\"");
  expect_contains(m, "needs one (fluid.method = \"none\")");
  expect_contains(m, "case.toml:");
}

TEST(MonitorSet, UnknownKindIsRefusedByTheSchema) {
  const auto m = error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"thermometer\"\n");
  expect_contains(m, "'monitors[0].kind' = \"thermometer\"");
  expect_contains(m, "\"probe\"");
}

TEST(MonitorSet, MissingAndMisplacedGeometry) {
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"probe\"\n"),
                  "key 'monitors[0].points' is not set: expected an array of points");
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"line\"\nfrom = [0.1, 0.1, 0.1]\n"),
                  "'monitors[0].to' is not set");
  expect_contains(error_of_case("sph", "[[monitors]]\nname = \"a\"\nkind = \"plane_average\"\naxis = \"z\"\n"),
                  "'monitors[0].level' is not set");
  const auto misplaced =
      error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"plane_average\"\naxis = \"z\"\nlevel = 1\n"
                           "points = [[0.5, 0.5, 0.5]]\n");
  expect_contains(misplaced, "'monitors[0].points'");
  expect_contains(misplaced, "only the keys of kind = \"plane_average\": axis, level, thickness");
}

TEST(MonitorSet, GeometryOutsideTheDomainAndBadAxes) {
  const auto outside =
      error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"probe\"\npoints = [[0.5, 0.5, 0.5], [0.5, 1.5, 1]]\n");
  expect_contains(outside, "'monitors[0].points' = [[0.5, 0.5, 0.5], [0.5, 1.5, 1]]");
  expect_contains(outside, "point 1 (0.5, 1.5, 1) is outside");
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"plane_average\"\naxis = \"z\"\n"
                                       "level = 2.5\n"),
                  "'monitors[0].level' = 2.5: expected a coordinate along z inside the domain, in [0, 2]");
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"plane_average\"\naxis = \"-z\"\n"
                                       "level = 1\n"),
                  "'monitors[0].axis' = \"-z\": expected one of \"x\", \"y\", \"z\"");
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"plane_average\"\naxis = \"w\"\n"
                                       "level = 1\n"),
                  "'monitors[0].axis' = \"w\"");
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"region_average\"\n"
                                       "lo = [0.5, 0.5, 0.5]\nhi = [0.9, 0.4, 0.9]\n"),
                  "'monitors[0].hi' = [0.9, 0.4, 0.9]: expected an upper corner above lo");
}

TEST(MonitorSet, KindsWhereTheyHaveNoMeaning) {
  expect_contains(error_of_case("fvm", "[[monitors]]\nname = \"a\"\nkind = \"fluid_extent\"\naxis = \"z\"\n"),
                  "needs a free surface");
  expect_contains(error_of_case("sph", "[[monitors]]\nname = \"a\"\nkind = \"solids\"\n"),
                  "'monitors[0].kind' = \"solids\": expected a kind that needs no spheres");
  expect_contains(error_of_case("none", one_sphere + "[[monitors]]\nname = \"a\"\nkind = \"solids\"\n"
                                                     "select = \"block\"\nblock = 0\n"),
                  "'monitors[0].block' = 0: expected a [[solids.blocks]] table to select, and the case has none");
  expect_contains(error_of_case("none", one_sphere + "[[monitors]]\nname = \"a\"\nkind = \"solids\"\nblock = 0\n"),
                  "no 'block' with select = \"all\"");
  expect_contains(error_of_case("none", one_sphere + "[[monitors]]\nname = \"a\"\nkind = \"solids\"\n"
                                                     "select = \"ids\"\nids = [0, 3]\n"),
                  "'monitors[0].ids' = [0, 3]: expected [first, last]: whole numbers, 0 <= first <= last <= 0");
  expect_contains(error_of_case("none", one_sphere + "[[monitors]]\nname = \"a\"\nkind = \"energy\"\n"
                                                     "[[monitors]]\nname = \"a\"\nkind = \"solids\"\n"),
                  "'monitors[1].name' = \"a\": expected a name no other monitor has");
  expect_contains(error_of_case("none", one_sphere + "[[monitors]]\nname = \"../a\"\nkind = \"energy\"\n"),
                  "'monitors[0].name' = \"../a\": expected a file name");
}

dem::ParticleStore one_store() {
  dem::ParticleStore store;
  dem::SphereSpec s;
  s.position = {0.5, 0.5, 0.5};
  s.radius = 0.002;
  s.density = 1000.0;
  store.add(s);
  return store;
}

std::vector<std::string> lines_of(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

const std::string dem_monitors = one_sphere +
                                 "[[monitors]]\nname = \"ball\"\nkind = \"solids\"\ninterval = 0.1\n"
                                 "[[monitors]]\nname = \"late\"\nkind = \"energy\"\ninterval = 0.2\nmean_from = 0.1\n";

// The sphere falls with vz = -t; observed every 0.05 s from 0 to t_end.
void drive(MonitorSet& set, dem::ParticleStore& store, int first_step, int last_step) {
  for (int k = first_step; k <= last_step; ++k) {
    const double t = 0.05 * k;
    store.velocity[0] = {0.0, 0.0, -t};
    store.position[0].z = 0.5 - 0.5 * t * t;
    if (set.due(t)) set.observe(t, nullptr, &store);
  }
}

TEST(MonitorSet, RowsAndSummaryOfHandDrivenSet) {
  const Config config = monitor_case("none", dem_monitors);
  const Domain domain = domain_from_config(config);
  const auto folder = fresh_folder("rows");
  io::OutputDir out(folder);
  MonitorSet set(config, domain, out, "none");
  EXPECT_EQ(set.names(), (std::vector<std::string>{"ball", "late"}));
  EXPECT_FALSE(std::filesystem::exists(folder));  // nothing written before the first row
  auto store = one_store();
  drive(set, store, 0, 6);  // t = 0 ... 0.3
  nlohmann::json results;
  set.finish(results);

  const auto ball = lines_of(folder / "monitors" / "ball.csv");
  ASSERT_EQ(ball.size(), 5u);  // header and t = 0, 0.1, 0.2, 0.3
  EXPECT_EQ(ball[0].substr(0, 25), "t,n,x_mean,y_mean,z_mean,");
  EXPECT_EQ(ball[2].substr(0, 6), "0.1,1,");
  const auto late = lines_of(folder / "monitors" / "late.csv");
  ASSERT_EQ(late.size(), 3u);  // t = 0, 0.2
  EXPECT_EQ(late[0], "t,fluid_ke,solids_ke,ke");

  const auto& b = results["monitors"]["ball"];
  EXPECT_EQ(b["kind"], "solids");
  EXPECT_EQ(b["samples"], 4);
  EXPECT_DOUBLE_EQ(b["t_last"].get<double>(), 0.3);
  EXPECT_DOUBLE_EQ(b["last"]["vz_mean"].get<double>(), -0.3);
  // The trapezoid mean of the linear vz = -t over [0, 0.3] is -0.15.
  EXPECT_NEAR(b["mean"]["vz_mean"].get<double>(), -0.15, 1e-15);
  EXPECT_DOUBLE_EQ(b["mean"]["n"].get<double>(), 1.0);
  EXPECT_TRUE(b["last"]["vx_mean"].get<double>() == 0.0);
  // mean_from = 0.1 leaves the row at t = 0 out: only t = 0.2 enters.
  const auto& l = results["monitors"]["late"];
  EXPECT_EQ(l["samples"], 2);
  EXPECT_EQ(l["mean_samples"], 1);
  const double m = 4.0 / 3.0 * std::numbers::pi * 0.002 * 0.002 * 0.002 * 1000.0;
  EXPECT_NEAR(l["mean"]["solids_ke"].get<double>(), 0.5 * m * 0.2 * 0.2, 1e-18);
  EXPECT_EQ(l["mean_window"][0].get<double>(), l["mean_window"][1].get<double>());
}

TEST(MonitorSet, RestartGivesTheSameResultsAndLaterRows) {
  const Config config = monitor_case("none", dem_monitors);
  const Domain domain = domain_from_config(config);
  const auto straight_folder = fresh_folder("straight"), half_folder = fresh_folder("half"),
             resumed_folder = fresh_folder("resumed");
  nlohmann::json straight_results, resumed_results;
  {
    io::OutputDir out(straight_folder);
    MonitorSet set(config, domain, out, "none");
    auto store = one_store();
    drive(set, store, 0, 12);
    set.finish(straight_results);
  }
  const auto checkpoint = half_folder / "checkpoint.bin";
  {
    io::OutputDir out(half_folder);
    MonitorSet set(config, domain, out, "none");
    auto store = one_store();
    drive(set, store, 0, 5);  // to t = 0.25: rows at 0, 0.1, 0.2
    io::CheckpointWriter writer(out.file("checkpoint.bin"));
    set.save(writer);
    writer.commit();
  }
  {
    io::OutputDir out(resumed_folder);
    MonitorSet set(config, domain, out, "none");
    io::CheckpointReader reader(checkpoint);
    set.load(reader);
    auto store = one_store();
    drive(set, store, 5, 12);  // t = 0.25 is not due again
    set.finish(resumed_results);
  }
  EXPECT_EQ(straight_results.dump(), resumed_results.dump());
  const auto straight = lines_of(straight_folder / "monitors" / "ball.csv");
  const auto resumed = lines_of(resumed_folder / "monitors" / "ball.csv");
  ASSERT_EQ(straight.size(), 8u);  // header and t = 0 ... 0.6
  ASSERT_EQ(resumed.size(), 5u);   // header and t = 0.3 ... 0.6
  EXPECT_EQ(resumed[0], straight[0]);
  for (std::size_t r = 1; r < resumed.size(); ++r) EXPECT_EQ(resumed[r], straight[r + 3]);

  // A restart whose monitor changed kind under the same name is refused.
  const Config changed = monitor_case("none", one_sphere + "[[monitors]]\nname = \"ball\"\nkind = \"energy\"\n");
  io::OutputDir out(fresh_folder("changed"));
  MonitorSet other(changed, domain, out, "none");
  io::CheckpointReader reader(checkpoint);
  expect_contains(input_error_of([&] { other.load(reader); }), "monitor 'ball' was of kind \"solids\"");
}

TEST(MonitorSet, ResolvedCaseBuildsTheSameMonitors) {
  // case.resolved.toml writes every default out; the monitors must read it back as given.
  const Config config = monitor_case(
      "sph", "[[monitors]]\nname = \"axis\"\nkind = \"line\"\nfrom = [0.5, 0.5, 0.1]\nto = [0.5, 0.5, 1.9]\n"
             "[[monitors]]\nname = \"top\"\nkind = \"fluid_extent\"\naxis = \"z\"\n"
             "[[monitors]]\nname = \"e\"\nkind = \"energy\"\n");
  const Config again = Config::parse(config.resolved_toml(), "case.resolved.toml", {}, full_schema());
  const Domain domain = domain_from_config(again);
  io::OutputDir out(fresh_folder("resolved"));
  MonitorSet set(again, domain, out, "sph");
  EXPECT_EQ(set.names(), (std::vector<std::string>{"axis", "top", "e"}));
  nlohmann::json results;
  set.finish(results);
  EXPECT_EQ(results["monitors"]["axis"]["points"].size(), 11u);  // the default n
}

TEST(MonitorSet, DefaultIntervalIsTheSeriesInterval) {
  // series_interval = 0.1 in the test case; a fluid monitor without a fluid pointer is a caller's bug.
  const Config config = monitor_case("fvm", "[[monitors]]\nname = \"e\"\nkind = \"energy\"\n");
  const Domain domain = domain_from_config(config);
  io::OutputDir out(fresh_folder("interval"));
  MonitorSet set(config, domain, out, "fvm");
  nlohmann::json results;
  EXPECT_TRUE(set.due(0.0));
  EXPECT_THROW(set.observe(0.0, nullptr, nullptr), std::logic_error);
  std::array<fvm::BoundaryFace, 6> walls{};
  fvm::FvmSolver solver(fvm::Grid(Vec3{0, 0, 0}, Vec3{1, 1, 2}, {2, 2, 4}, walls), fvm::FvmSettings{});
  const FvmFluidFields fields(solver);
  set.observe(0.0, &fields, nullptr);
  EXPECT_FALSE(set.due(0.0999));
  EXPECT_TRUE(set.due(0.1 - 1e-12));  // within 1e-9 of an interval
  set.finish(results);
  EXPECT_DOUBLE_EQ(results["monitors"]["e"]["interval"].get<double>(), 0.1);
}

}  // namespace
}  // namespace laden::run
