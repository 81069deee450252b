// The paper's SPH validation cases run through the laden program, as a user
// would, with the tolerances of issue 3 (never widened):
//   poiseuille        rel. L2 error < 3% at 1.2, 6, 30 ms; wall slip < 2% of the centre velocity
//   cylinder_lattice  steady (mean velocity changes < 0.5% over the last 10%); within 5% of
//                     Sangani & Acrivos; cubic and quintic spline via --set
//   hydrostatic       pressure within 2% of rho g z deeper than 2h (the case runs with delta-SPH)
//   poiseuille and cylinder_lattice again with delta-SPH density diffusion switched on (issue 6)
// plus bit-exact restart and the exit codes of bad input and unstable runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "paper_case_run.hpp"

namespace fs = std::filesystem;

namespace {

using CaseRun = laden::testing::PaperCaseRun;

CaseRun run_case(const std::string& name, const std::string& out_name, const std::vector<std::string>& sets,
                 const std::string& extra = "") {
  return laden::testing::run_paper_case("laden-sph-validation", name, out_name, sets, extra);
}

std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

static void expect_poiseuille_matches_morris(const std::string& out_name, const std::vector<std::string>& sets) {
  const CaseRun r = run_case("poiseuille", out_name, sets);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& results = r.summary["results"];
  ASSERT_EQ(results["profiles"].size(), 3u);
  for (const auto& p : results["profiles"]) {
    const double t = p["t"];
    EXPECT_LT(p["rel_l2_error"].get<double>(), 0.03) << "t = " << t;
    EXPECT_LT(p["wall_slip_ratio"].get<double>(), 0.02) << "t = " << t;
    std::cout << out_name << " t = " << t << " s: rel L2 error " << p["rel_l2_error"] << ", wall slip "
              << p["wall_slip_ratio"] << "\n";
  }
  for (const char* f : {"profiles/u_t0.0012.csv", "profiles/u_t0.006.csv", "profiles/u_t0.03.csv"})
    EXPECT_EQ(first_line(r.out / f), "y,u,u_exact") << f;
  EXPECT_TRUE(fs::exists(r.out / "fluid.pvd"));
  EXPECT_TRUE(fs::exists(r.out / "series.csv"));
}

TEST(SphPaperCases, PoiseuilleMatchesMorrisSeries) { expect_poiseuille_matches_morris("poiseuille", {}); }

// Issue 6: the delta-SPH option must leave the validation cases right.
TEST(SphPaperCases, PoiseuilleMatchesMorrisSeriesWithDensityDiffusion) {
  expect_poiseuille_matches_morris("poiseuille_diffusion", {"sph.density_diffusion=0.1"});
}

class CylinderLattice : public ::testing::TestWithParam<std::string> {};

static void expect_cylinder_lattice_matches_sangani_acrivos(const std::string& kernel, const std::string& out_name,
                                                          std::vector<std::string> sets) {
  sets.push_back("sph.kernel=\"" + kernel + "\"");
  const CaseRun r = run_case("cylinder_lattice", out_name, sets);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& results = r.summary["results"];
  EXPECT_EQ(results["kernel"], kernel);
  const double u = results["mean_velocity"], reference = results["reference_mean_velocity"];
  std::cout << out_name << ": mean velocity " << u << " m/s, Sangani & Acrivos " << reference << " m/s ("
            << 100 * (u - reference) / reference << "%), change over the last 10% "
            << 100 * results["steady_change"].get<double>() << "%, max-min "
            << 100 * results["steady_variation"].get<double>() << "%\n";
  EXPECT_LT(results["steady_change"].get<double>(), 0.005);
  EXPECT_LT(std::abs(u - reference) / reference, 0.05);
  EXPECT_EQ(first_line(r.out / "profiles/cut1.csv"), "y,u");
  EXPECT_EQ(first_line(r.out / "profiles/cut2.csv"), "y,u");
}

TEST_P(CylinderLattice, SteadyMeanVelocityMatchesSanganiAcrivos) {
  expect_cylinder_lattice_matches_sangani_acrivos(GetParam(), "cylinder_lattice_" + GetParam(), {});
}

// Issue 6: the delta-SPH option must leave the validation cases right.
TEST_P(CylinderLattice, SteadyMeanVelocityMatchesSanganiAcrivosWithDensityDiffusion) {
  expect_cylinder_lattice_matches_sangani_acrivos(GetParam(), "cylinder_lattice_diffusion_" + GetParam(),
                                                  {"sph.density_diffusion=0.1"});
}

INSTANTIATE_TEST_SUITE_P(Kernels, CylinderLattice, ::testing::Values("cubic_spline", "quintic_spline"));

TEST(SphPaperCases, HydrostaticPressureFollowsRhoGZ) {
  const CaseRun r = run_case("hydrostatic", "hydrostatic", {});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto& results = r.summary["results"];
  std::cout << "hydrostatic: max layer error " << results["max_relative_pressure_error"] << " over "
            << results["layers_checked"] << " layers deeper than 2h\n";
  EXPECT_LT(results["max_relative_pressure_error"].get<double>(), 0.02);
  EXPECT_GE(results["layers_checked"].get<int>(), 15);
  EXPECT_EQ(first_line(r.out / "profiles/pressure.csv"), "z,depth,p,p_hydrostatic");
}

TEST(SphPaperCases, RestartIsBitExact) {
  const std::vector<std::string> common{"sph.analysis.times=[0.0012, 0.003]", "case.checkpoint_interval=0.003"};
  auto whole = common;
  whole.push_back("case.end_time=0.006");
  const CaseRun a = run_case("poiseuille", "restart_whole", whole);
  ASSERT_EQ(a.exit_code, 0) << a.output;
  auto half = common;
  half.push_back("case.end_time=0.003");
  const CaseRun b = run_case("poiseuille", "restart_half", half);
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const CaseRun c = run_case("poiseuille", "restart_rest", whole, "--restart " + (b.out / "checkpoint.bin").string());
  ASSERT_EQ(c.exit_code, 0) << c.output;
  // The fluid's state at the end (time, step, particles, rates, neighbour
  // list, analysis) must agree byte for byte: the state digest is over those
  // bytes alone (the checkpoint's runner counters and checksum legitimately differ).
  ASSERT_TRUE(a.summary.contains("state_digest"));
  EXPECT_EQ(a.summary["state_digest"], c.summary["state_digest"]);
  const std::string whole_state = bytes(a.out / "checkpoint.bin"), restarted = bytes(c.out / "checkpoint.bin");
  ASSERT_NE(whole_state.find("sph-fluid"), std::string::npos);
  ASSERT_NE(restarted.find("sph-fluid"), std::string::npos);
  EXPECT_EQ(a.summary["results"]["profiles"], c.summary["results"]["profiles"]);
}

TEST(SphPaperCases, UnknownKernelIsBadInput) {
  const CaseRun r = run_case("poiseuille", "bad_kernel", {"sph.kernel=\"gaussian\""});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const char* name : {"cubic_spline", "quintic_spline", "wendland_c2"})
    EXPECT_NE(r.output.find(name), std::string::npos) << r.output;
}

TEST(SphPaperCases, UnstableRunStopsWithExitCode3) {
  // A sound speed far below the flow speed: the density guard must stop it.
  const CaseRun r = run_case("poiseuille", "unstable", {"sph.sound_speed=0.01", "sph.dt.max=1e-5"});
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("fluid particle"), std::string::npos) << r.output;
}

// Issue 13: water at rest in the single-particle container stays at rest:
// its rms velocity 1.2 s after the start is below 0.7 mm/s, 1% of the 2 mm
// sphere's terminal velocity (the threshold), and so is the largest
// rms once the settling ends (0.3 s): a one-way sphere falls through the
// fluid from then on. The case file's fluid (Wendland C2, artificial
// viscosity 0.05, its 0.3 s of settling, its packing sph.packing.*, both
// stages) with the one-way runs' delta-SPH 0.1, at dx = 8 mm, h = 12 mm (the
// quick tier's fluid): the case file's dx = 5.33 mm takes 2-3 min per run on
// one thread, too long for the suite (measured there with the ghosts: 0.34
// mm/s at 1.2 s, at most 0.51 mm/s, docs/sph.md). On the simple cubic start
// lattice the fluid is not still: under a positive pressure the lattice's
// long transverse waves have a negative stiffness (docs/sph.md), and the
// columns along the walls slide (rms 1.55 mm/s with the ghosts, 1.21 mm/s
// with adami at 1.2 s); the packing's first stage (src/run/sph_packing.hpp)
// starts it on a stable arrangement, but of its own conditions (0.52 mm/s at
// 1.2 s, at most 0.82 after the settling with the ghosts); its second stage
// (src/run/sph_gravity_relaxation.hpp) relaxes it to the run's equilibrium
// under gravity.
struct FluidAtRest {
  double rms_at_end = 0.0;          // m/s, at t = 1.2 s
  double largest_after_settling = 0.0;  // m/s, t >= 0.3 s
};

static FluidAtRest fluid_at_rest(const std::string& wall_model) {
  const CaseRun r = run_case("single_particle", "single_particle_fluid_only_" + wall_model,
                             {"solids.spheres=[]", "sph.spacing=0.008", "sph.smoothing_length=0.012",
                              "sph.density_diffusion=0.1", "case.end_time=1.2", "case.output_interval=0.0",
                              "sph.wall.model=\"" + wall_model + "\""});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::ifstream series(r.out / "series.csv");
  std::string line;
  std::getline(series, line);
  EXPECT_EQ(line.rfind("t,dt,kinetic_energy,", 0), 0u) << line;
  const double mass = 1000.0 * 0.1001 * 0.1001 * 0.1159;  // rho0 times the case file's fill box
  FluidAtRest still;
  double t_end = 0.0;
  while (std::getline(series, line)) {
    if (line.empty()) continue;
    std::stringstream row(line);
    std::string t, dt, kinetic;
    std::getline(row, t, ','), std::getline(row, dt, ','), std::getline(row, kinetic, ',');
    const double rms = std::sqrt(2.0 * std::stod(kinetic) / mass);
    t_end = std::stod(t);
    still.rms_at_end = rms;
    if (t_end >= 0.3) still.largest_after_settling = std::max(still.largest_after_settling, rms);
  }
  std::cout << "fluid at rest (" << wall_model << "): rms velocity " << 1000 * still.rms_at_end << " mm/s at t = "
            << t_end << " s, at most " << 1000 * still.largest_after_settling << " mm/s after the settling\n";
  return still;
}

constexpr double still_rms_velocity = 0.7e-3;  // m/s, issue 13: 1% of the 2 mm sphere's terminal velocity

TEST(SphPaperCases, FluidAtRestInTheSingleParticleContainerStaysStillGhostWalls) {
  const auto still = fluid_at_rest("ghost");
  EXPECT_LT(still.rms_at_end, still_rms_velocity);
  EXPECT_LT(still.largest_after_settling, still_rms_velocity);
}

TEST(SphPaperCases, FluidAtRestInTheSingleParticleContainerStaysStillAdamiWalls) {
  const auto still = fluid_at_rest("adami");
  EXPECT_LT(still.rms_at_end, still_rms_velocity);
  EXPECT_LT(still.largest_after_settling, still_rms_velocity);
}

// The coupled SPH fluid starts from the packed fill too (issue 13): once the
// coupled set-up rebuilt the lattice, so a one-way sphere fell through an
// unpacked fluid whatever sph.packing.steps said (+3.6% off the force balance
// at d = 2 mm, reduced). The first frame of a coupled run holds the same
// positions as the fluid-only run of the case, and not the lattice's.
static std::vector<double> first_frame_fluid_positions(const std::string& out_name, std::vector<std::string> sets) {
  for (const char* s : {"sph.spacing=0.008", "sph.smoothing_length=0.012", "case.end_time=0.002",
                        "case.output_interval=0.0", "case.vtk_format=\"ascii\"", "sph.settling.duration=0.001",
                        "coupling.release_time=0.001", "coupling.mode=\"one-way\""})
    sets.push_back(s);
  const CaseRun r = run_case("single_particle", out_name, sets);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const std::string vtp = bytes(r.out / "vtk" / "fluid_000000.vtp");
  const auto points = vtp.find("<Points>");
  EXPECT_NE(points, std::string::npos) << out_name;
  if (points == std::string::npos) return {};
  const auto begin = vtp.find('>', vtp.find("<DataArray", points)) + 1, end = vtp.find("</DataArray>", begin);
  std::stringstream text(vtp.substr(begin, end - begin));
  std::vector<double> xyz;
  for (double v; text >> v;) xyz.push_back(v);
  return xyz;
}

TEST(SphPaperCases, CoupledFluidStartsFromThePackedFill) {
  const auto coupled = first_frame_fluid_positions("packed_coupled", {"sph.packing.steps=50"});
  const auto alone = first_frame_fluid_positions("packed_alone", {"sph.packing.steps=50", "solids.spheres=[]"});
  const auto lattice = first_frame_fluid_positions("lattice_coupled", {"sph.packing.steps=0"});
  ASSERT_FALSE(coupled.empty());
  ASSERT_EQ(coupled.size(), alone.size());
  ASSERT_EQ(coupled.size(), lattice.size());
  double from_alone = 0.0, from_lattice = 0.0;
  for (std::size_t k = 0; k < coupled.size(); ++k) {
    from_alone = std::max(from_alone, std::abs(coupled[k] - alone[k]));
    from_lattice = std::max(from_lattice, std::abs(coupled[k] - lattice[k]));
  }
  EXPECT_EQ(from_alone, 0.0);
  EXPECT_GT(from_lattice, 0.01 * 0.008);  // the packing's jitter alone is 0.05 dx
}
