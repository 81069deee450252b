// Throughput of the FVM solver on the 3D lid-driven cavity of issue 5:
// a cube of side 0.1 m, lid (y = 0.1 m) at 1 m/s along x, nu = 0.01 m^2/s
// (Re = 10), N^3 cells, a fixed dt from the Courant number. Prints
// cell-steps per second; bench/fvm_vs_icofoam.sh runs it beside icoFoam.
//   bench_fvm_lid_driven_cavity [--cells N] [--steps S] [--courant C]
//                               [--tolerance T] [--threads P] [--solver NAME]
//                               [--momentum-solver NAME]
#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fvm_solver.hpp"

using namespace laden;
using namespace laden::fvm;

int main(int argc, char** argv) {
  int cells = 64, steps = 50, threads = 0;
  double courant = 0.3, tolerance = 1e-6;
  std::string solver_name = "multigrid_cg", momentum_solver = "jacobi_cg";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* value = argv[i + 1];
    if (key == "--cells") cells = std::atoi(value);
    else if (key == "--steps") steps = std::atoi(value);
    else if (key == "--courant") courant = std::atof(value);
    else if (key == "--tolerance") tolerance = std::atof(value);
    else if (key == "--threads") threads = std::atoi(value);
    else if (key == "--solver") solver_name = value;
    else if (key == "--momentum-solver") momentum_solver = value;
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  if (threads > 0) omp_set_num_threads(threads);
  const double side = 0.1, lid = 1.0, nu = 0.01;
  std::array<BoundaryFace, 6> faces;
  for (auto& f : faces) f.kind = FaceKind::no_slip;
  faces[3].wall_velocity = Vec3{lid, 0.0, 0.0};  // y hi
  FvmSettings settings;
  settings.density = 1.0;
  settings.viscosity = nu;
  settings.pressure_solver = solver_name;
  settings.momentum_solver = momentum_solver;
  settings.pressure.tolerance = tolerance;
  settings.pressure_norm_full = true;  // OpenFOAM's normalisation of the p residual
  settings.momentum.tolerance = 1e-5;  // as the icoFoam case's U solver
  FvmSolver solver(Grid(Vec3{}, Vec3{side, side, side}, {cells, cells, cells}, faces), settings);
  const double dt = courant * (side / cells) / lid;

  auto cpu_seconds = [] {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_utime.tv_sec + usage.ru_stime.tv_sec + 1e-6 * (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  };
  int pressure_iterations = 0, momentum_iterations = 0;
  const double cpu_start = cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  for (int s = 0; s < steps; ++s) {
    solver.advance(dt);
    pressure_iterations += solver.last_step().pressure.iterations;
    for (const auto& m : solver.last_step().momentum) momentum_iterations += m.iterations;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = cpu_seconds() - cpu_start;
  const double cell_steps = double(cells) * cells * cells * steps;
  std::printf("laden fvm cavity: cells %d^3, steps %d, dt %.6g s, threads %d, solver %s, tolerance %.1e\n", cells,
              steps, dt, omp_get_max_threads(), solver_name.c_str(), tolerance);
  std::printf("  wall time %.3f s, %.4g cell-steps/s, pressure iterations/step %.1f, momentum iterations/step %.1f\n",
              seconds, cell_steps / seconds, double(pressure_iterations) / steps,
              double(momentum_iterations) / steps);
  std::printf("  max |u| %.6f m/s, kinetic energy %.6e J, continuity residual %.2e\n", solver.max_speed(),
              solver.kinetic_energy(), solver.continuity_residual());
  std::printf("  cpu time %.3f s (all threads): %.4g cell-steps per cpu-second\n", cpu, cell_steps / cpu);
  std::printf("cell_steps_per_second=%.6g\n", cell_steps / seconds);
  std::printf("cell_steps_per_cpu_second=%.6g\n", cell_steps / cpu);
  return 0;
}
