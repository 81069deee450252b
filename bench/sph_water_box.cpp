// Throughput of the SPH fluid: a 3D water box at the paper's resolution
// (h/dx = 1.5, cubic spline, Tait EOS with c = 20 m/s, Morris viscosity),
// closed by no-slip ghost walls with an open top, under gravity, from a
// hydrostatic start. Reports particle-steps per second and the resident
// memory per particle. Args: particles (about 21,000 or 1,000,000), threads.
// `--profile-steps=N [--particles=P] [--lanes=L]` runs N steps after the
// warm-up without the benchmark harness (for valgrind --tool=callgrind, perf
// and CPU time), with the pair loop's build of L lanes (2, 4 or 8; default 4,
// the portable one); `--wall-model=adami` closes the box with the fixed wall
// particles of Adami et al. 2012 instead of the ghosts; `--shuffle` puts
// the particles in a random order first (seeded), as a fluid that has mixed
// for a long time holds them.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numeric>
#include <random>
#include <fstream>
#include <string>

#include "fluid_pair_list.hpp"
#include "lattice.hpp"
#include "wcsph_solver.hpp"

using namespace laden;
using namespace laden::sph;

namespace {

double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * 4096.0;
}

struct WaterBox {
  Domain domain;
  WcsphParameters parameters;
  FluidParticles particles;
};

WaterBox water_box(long target, int lanes = 4) {
  const double dx = 0.00533, h = 1.5 * dx, c = 20.0, g = 9.81;
  // nx = ny, nz = nx - 1: 28 x 28 x 27 = 21,168; 100 x 100 x 100 for a million.
  const int nx = static_cast<int>(std::lround(std::cbrt(static_cast<double>(target))));
  const int nz = target >= 1000000 ? nx : nx - 1;
  WaterBox box;
  box.domain.dimension = 3;
  box.domain.lo = Vec3{0, 0, 0};
  box.domain.hi = Vec3{nx * dx, nx * dx, 1.5 * nz * dx};
  const char* names[5] = {"xlo", "xhi", "ylo", "yhi", "zlo"};
  for (int f = 0; f < 5; ++f) {
    WallPlane w;
    w.name = names[f];
    w.point = (f % 2 == 0) ? box.domain.lo : box.domain.hi;
    w.normal[f / 2] = (f % 2 == 0) ? 1.0 : -1.0;
    box.domain.walls.push_back(w);
  }
  auto& p = box.parameters;
  p.rates.eos = {1000.0, c, 7.0, 0.0};
  p.rates.kinematic_viscosity = 1e-6;
  p.rates.gravity = Vec3{0, 0, -g};
  p.rates.wall_min_distance = 0.25 * dx;
  p.rates.lanes = lanes;
  p.spacing = dx;
  p.neighbour_skin = 0.2 * h;
  const auto points = fill_lattice({{box.domain.lo, Vec3{nx * dx, nx * dx, nz * dx}, dx}}, 3, nullptr);
  for (const auto& pt : points) {
    const double rho = p.rates.eos.density_at(1000.0 * g * (nz * dx - pt.position.z));
    box.particles.add(pt.position, Vec3{}, rho, rho * pt.cell_volume);
  }
  return box;
}

void BM_SphWaterBox(benchmark::State& state) {
  const long target = state.range(0);
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);
  const double before = resident_bytes();
  WaterBox box = water_box(target);
  const std::size_t n = box.particles.size();
  WcsphSolver solver(box.parameters, make_kernel("cubic_spline", 1.5 * 0.00533, 3), box.domain,
                     walls_from_domain(box.domain), std::move(box.particles));
  solver.initialize();
  for (int s = 0; s < 5; ++s) solver.advance(solver.stable_time_step());  // warm-up
  const double memory = resident_bytes() - before;
  const auto builds = solver.neighbour_builds();
  for (auto _ : state) solver.advance(solver.stable_time_step());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
  state.counters["particles"] = static_cast<double>(n);
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["bytes_per_particle"] = memory / static_cast<double>(n);
  state.counters["pairs_per_particle"] = static_cast<double>(solver.neighbours().pair_count()) / n;
  state.counters["list_builds"] = static_cast<double>(solver.neighbour_builds() - builds);
}

}  // namespace

BENCHMARK(BM_SphWaterBox)
    ->ArgNames({"particles", "threads"})
    ->Args({21000, 1})
    ->Args({21000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(3.0);
BENCHMARK(BM_SphWaterBox)
    ->ArgNames({"particles", "threads"})
    ->Args({1000000, 1})
    ->Args({1000000, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(10);

namespace {

// One build of the fluid's pair list (FluidPairList::build) for the box.
void BM_SphFluidPairListBuild(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  WaterBox box = water_box(state.range(0));
  const double h = 1.5 * 0.00533;
  FluidPairList list(box.domain, 2.0 * h, box.parameters.neighbour_skin);
  const auto walls = walls_from_domain(box.domain);
  for (auto _ : state) list.build(box.particles.position, walls);
  state.counters["particles"] = static_cast<double>(box.particles.size());
  state.counters["pairs_per_particle"] = static_cast<double>(list.pair_count()) / box.particles.size();
}

}  // namespace

BENCHMARK(BM_SphFluidPairListBuild)
    ->ArgNames({"particles", "threads"})
    ->Args({21000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Fixed number of steps of the 21,000-particle box (or --particles), threads
// from OMP_NUM_THREADS; prints wall and CPU-time rates.
// The particles in a random order, each keeping its id.
void shuffle(FluidParticles& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937(42));
  FluidParticles out;
  for (std::size_t a : order) {
    out.add(p.position[a], p.velocity[a], p.density[a], p.mass[a]);
    out.id.back() = p.id[a];
  }
  p = std::move(out);
}

int profile(long particles, int steps, int lanes, WallModel wall_model, bool shuffled) {
  WaterBox box = water_box(particles, lanes);
  if (shuffled) shuffle(box.particles);
  box.parameters.wall_model = wall_model;
  const std::size_t n = box.particles.size();
  WcsphSolver solver(box.parameters, make_kernel("cubic_spline", 1.5 * 0.00533, 3), box.domain,
                     walls_from_domain(box.domain), std::move(box.particles));
  solver.initialize();
  for (int s = 0; s < 5; ++s) solver.advance(solver.stable_time_step());
  const double cpu0 = cpu_seconds();
  const auto wall0 = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) solver.advance(solver.stable_time_step());
  const double cpu = cpu_seconds() - cpu0;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const double work = static_cast<double>(n) * steps;
  std::printf("particles %zu threads %d lanes %d steps %d pairs/particle %.2f wall model %s%s\n", n,
              omp_get_max_threads(), lanes, steps,
              static_cast<double>(solver.neighbours().pair_count()) / static_cast<double>(n),
              wall_model == WallModel::adami ? "adami" : "ghost", shuffled ? ", shuffled" : "");
  std::printf("wall %.3f s: %.3e particle-steps/s; cpu %.3f s: %.3e particle-steps per cpu-s\n", wall, work / wall,
              cpu, work / cpu);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  long particles = 21000;
  int steps = 0, lanes = 4;
  WallModel wall_model = WallModel::ghost;
  bool shuffled = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--profile-steps=", 16) == 0) steps = std::atoi(argv[i] + 16);
    if (std::strncmp(argv[i], "--particles=", 12) == 0) particles = std::atol(argv[i] + 12);
    if (std::strncmp(argv[i], "--lanes=", 8) == 0) lanes = std::atoi(argv[i] + 8);
    if (std::strcmp(argv[i], "--wall-model=adami") == 0) wall_model = WallModel::adami;
    if (std::strcmp(argv[i], "--shuffle") == 0) shuffled = true;
  }
  if (steps > 0) return profile(particles, steps, lanes, wall_model, shuffled);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
