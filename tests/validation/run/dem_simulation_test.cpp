// The DEM-alone simulation (fluid.method = "none") end to end: case keys and
// their validation, a bed settling under gravity, exact restart through a
// checkpoint, the same result on 1 and 2 threads, and the numerical guards.
#include <gtest/gtest.h>

#include <omp.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "case_keys.hpp"
#include "dem_setup.hpp"
#include "coupled_simulation.hpp"
#include "errors.hpp"
#include "program.hpp"
#include "runner.hpp"

namespace laden::run {
namespace {

// The program's own schema, as `laden run` validates cases.
Schema dem_schema() { return full_schema(); }

const char* bed_case = R"(
[case]
name = "bed"
end_time = 0.04
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.03, 0.03, 0.06]
periodic = ["x"]
[[solids.blocks]]
origin = [0.0025, 0.0025, 0.004]
counts = [6, 6, 5]
spacing = 0.005
jitter = 0.8
[[solids.blocks]]
origin = [0.01, 0.01, 0.035]
counts = [3, 3, 2]
spacing = 0.00533
clump = true
[[solids.spheres]]
position = [0.02, 0.02, 0.05]
velocity = [0.1, 0.0, -0.2]
[dem]
kn = 2000.0
restitution = 0.5
friction = 0.5
)";

Config parse(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return Config::parse(text, "bed.toml", overrides, dem_schema());
}

std::string saved_state(const Simulation& sim, const std::filesystem::path& file) {
  io::CheckpointWriter w(file);
  sim.save(w);
  w.commit();
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::filesystem::path fresh(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("laden_dem_sim_" + name);
  std::filesystem::remove_all(p);
  return p;
}

void run_until(Simulation& sim, double t) {
  while (sim.time() < t) sim.advance();
}

TEST(DemSimulation, RestartThroughACheckpointIsBitExact) {
  const Config config = parse(bed_case);
  const Domain domain = domain_from_config(config);
  io::OutputDir out(fresh("restart"));
  auto straight = make_coupled_simulation(config, domain, out);
  straight->schedule_stop(0.02);
  run_until(*straight, 0.04);

  auto first = make_coupled_simulation(config, domain, out);
  first->schedule_stop(0.02);
  run_until(*first, 0.02);
  const auto checkpoint = fresh("restart.bin");
  saved_state(*first, checkpoint);
  auto resumed = make_coupled_simulation(config, domain, out);
  io::CheckpointReader reader(checkpoint);
  resumed->load(reader);
  EXPECT_EQ(resumed->time(), 0.02);
  run_until(*resumed, 0.04);
  EXPECT_EQ(straight->step_count(), resumed->step_count());
  EXPECT_TRUE(saved_state(*straight, fresh("a.bin")) == saved_state(*resumed, fresh("b.bin")));

  // The comparison can fail: a different gravity gives another state.
  const Config other = parse(bed_case, {"solids.gravity=[0,0,-9]"});
  auto changed = make_coupled_simulation(other, domain, out);
  run_until(*changed, 0.04);
  EXPECT_FALSE(saved_state(*straight, fresh("a.bin")) == saved_state(*changed, fresh("c.bin")));
}

TEST(DemSimulation, OneAndTwoThreadsGiveTheSameBits) {
  // 2304 spheres (two blocks of 12 x 12 x 8): large enough for the loops to run on threads.
  // Two jittered blocks thrown at each other: contacts within a few dozen steps.
  const Config config = parse(R"(
[case]
end_time = 0.002
[domain]
lo = [0.0, 0.0, 0.0]
hi = [0.0492, 0.0492, 0.1]
periodic = ["x", "y"]
[[solids.blocks]]
origin = [0.00205, 0.00205, 0.003]
counts = [12, 12, 8]
spacing = 0.0041
jitter = 0.9
[[solids.blocks]]
origin = [0.00205, 0.00205, 0.0363]
counts = [12, 12, 8]
spacing = 0.0041
jitter = 0.9
seed = 2
velocity = [0.0, 0.0, -1.0]
[dem]
kn = 2000.0
)");
  const Domain domain = domain_from_config(config);
  io::OutputDir out(fresh("threads"));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  auto one = make_coupled_simulation(config, domain, out);
  run_until(*one, 0.002);
  omp_set_num_threads(2);
  auto two = make_coupled_simulation(config, domain, out);
  run_until(*two, 0.002);
  omp_set_num_threads(threads);
  EXPECT_GT(one->series_values()[6], 0.0);  // contacts happened
  EXPECT_TRUE(saved_state(*one, fresh("one.bin")) == saved_state(*two, fresh("two.bin")));
}

TEST(DemSimulation, RunWritesSeriesFramesAndSummary) {
  const Config config = parse(bed_case, {"case.output_interval=0.02"});
  const Domain domain = domain_from_config(config);
  const auto root = fresh("run");
  io::OutputDir out(root);
  auto sim = make_coupled_simulation(config, domain, out);
  RunOptions options;
  options.case_name = "bed";
  options.quiet = true;
  ASSERT_EQ(run_to_end(*sim, config, out, options), exit_code::ok);
  EXPECT_TRUE(std::filesystem::exists(root / "series.csv"));
  EXPECT_TRUE(std::filesystem::exists(root / "particles.pvd"));
  EXPECT_TRUE(std::filesystem::exists(root / "vtk/particles_000000.vtp"));
  std::ifstream series(root / "series.csv");
  std::string header;
  std::getline(series, header);
  EXPECT_EQ(header.rfind("t,kinetic_energy,max_speed", 0), 0u) << header;
  EXPECT_DOUBLE_EQ(sim->time(), 0.04);
}

TEST(DemSimulation, UnphysicalValuesAreRejected) {
  EXPECT_THROW(parse(bed_case, {"solids.density=-5"}), InputError);
  EXPECT_THROW(parse(bed_case, {"dem.restitution=1.5"}), InputError);
  EXPECT_THROW(parse(bed_case, {"dem.friction=-0.1"}), InputError);
  EXPECT_THROW(parse(bed_case, {"dem.normal_model=\"hertzian\""}), InputError);
  EXPECT_THROW(parse(bed_case, {"dem.time_step=0"}), InputError);
  const Domain domain = domain_from_config(parse(bed_case));
  io::OutputDir out(fresh("bad"));
  // Cross-key checks made while building.
  try {
    make_coupled_simulation(parse(bed_case, {"dem.collision_time=1e-4"}), domain, out);
    FAIL() << "kn and collision_time together were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dem.collision_time"), std::string::npos) << e.what();
  }
  try {
    make_coupled_simulation(parse(bed_case, {"dem.time_step=1e-3"}), domain, out);
    FAIL() << "a time step above t_c/5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t_c"), std::string::npos) << e.what();
  }
  try {
    std::string text = bed_case;
    text.replace(text.find("counts = [6, 6, 5]"), 18, "counts = [6, 6, 0.5]");
    make_coupled_simulation(parse(text), domain, out);
    FAIL() << "a fractional count was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("counts"), std::string::npos) << e.what();
  }
}

TEST(DemSimulation, SphereLeavingTheDomainStopsTheRun) {
  // An open top: the fast sphere flies out through it.
  const Config config = parse(std::string(bed_case) + R"(
[[walls]]
face = "zhi"
fluid = "open"
)",
                              {"solids.spheres[0].velocity=[0, 0, 3]"});
  const Domain domain = domain_from_config(config);
  io::OutputDir out(fresh("leave"));
  auto sim = make_coupled_simulation(config, domain, out);
  try {
    run_until(*sim, 0.04);
    FAIL() << "the sphere left unnoticed";
  } catch (const NumericalError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("left the domain"), std::string::npos) << message;
    EXPECT_NE(message.find("sphere 198"), std::string::npos) << message;  // 180 + 18 spheres before it
    EXPECT_NE(message.find("t = "), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace laden::run
