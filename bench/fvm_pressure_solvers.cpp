// The FVM's pressure systems solved by multigrid_cg and by hypre's PCG with
// PFMG (and SMG where it applies) at one rank, to the same laden tolerance
// (the normalised residual of linear_solver.hpp): set-up time, time per solve
// and iterations, each the minimum of --repeat runs with the spread.
// Called by bench/fvm_pressure_solvers.sh; run with OMP_NUM_THREADS=1.
//
// The systems have the projection's form (pressure_projection.cpp, no implicit
// source): coupling beta_f V / h_a^2 with beta_f the face mean of eps, walls
// closed, the top open (psi = 0 half a cell away) or closed (singular); eps is
// 0.4 in a bed filling the lower third and 1 above, with a smooth ripple.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "hypre_struct_solver.hpp"
#include "linear_solver.hpp"

using namespace laden::fvm;

namespace {

StencilMatrix projection_operator(std::array<int, 3> n, std::array<double, 3> h, bool open_top) {
  auto eps = [&](int i, int j, int k) {
    const double z = (k + 0.5) / n[2];
    const double bed = z < 1.0 / 3.0 ? 0.4 : 1.0;
    return bed * (1.0 + 0.05 * std::sin(6.0 * i / n[0]) * std::cos(5.0 * j / n[1]));
  };
  StencilMatrix A;
  A.resize(n, {false, false, false});
  const double V = h[0] * h[1] * h[2];
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int pos[3] = {i, j, k};
        const std::size_t c = A.id(i, j, k);
        for (int a = 0; a < 3; ++a) {
          int up[3] = {i, j, k};
          ++up[a];
          if (pos[a] + 1 < n[a]) {
            const double w = 0.5 * (eps(i, j, k) + eps(up[0], up[1], up[2])) * V / (h[a] * h[a]);
            A.coupling[a][c] = w;
          } else if (a == 2 && open_top) {
            A.diag[c] += 2.0 * eps(i, j, k) * V / (h[a] * h[a]);
          }
        }
      }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t c = A.id(i, j, k);
        double sum = A.coupling[0][c] + A.coupling[1][c] + A.coupling[2][c];
        if (i > 0) sum += A.coupling[0][A.id(i - 1, j, k)];
        if (j > 0) sum += A.coupling[1][A.id(i, j - 1, k)];
        if (k > 0) sum += A.coupling[2][A.id(i, j, k - 1)];
        A.diag[c] += sum;
      }
  return A;
}

// A divergence with every scale: smooth modes and a deterministic hash noise.
std::vector<double> divergence(const StencilMatrix& A) {
  std::vector<double> b(A.size());
  for (int k = 0; k < A.n[2]; ++k)
    for (int j = 0; j < A.n[1]; ++j)
      for (int i = 0; i < A.n[0]; ++i) {
        const double x = (i + 0.5) / A.n[0], y = (j + 0.5) / A.n[1], z = (k + 0.5) / A.n[2];
        const std::size_t c = A.id(i, j, k);
        const double noise = std::sin(12.9898 * double(c) + 78.233) * 43758.5453;
        b[c] = std::sin(3.0 * x) * std::cos(2.0 * y) * z + 0.2 * (noise - std::floor(noise) - 0.5);
      }
  return b;
}

std::unique_ptr<LinearSolver> make(const std::string& name) {
  if (name == "hypre_smg_cg") return std::make_unique<HypreStructSolver>(name, StructPreconditioner::smg);
  return make_linear_solver(name);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Stats {
  double min = 1e300, max = 0.0;
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
  double spread() const { return min > 0.0 ? (max - min) / min : 0.0; }
};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  double tolerance = 1e-8;  // fvm.pressure_tolerance's default
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--repeat") repeat = std::atoi(argv[i + 1]);
    else if (key == "--tolerance") tolerance = std::atof(argv[i + 1]);
  }
  struct System {
    std::string label;
    std::array<int, 3> n;
    std::array<double, 3> h;
    bool open_top;
  };
  // porous_block_settling's FVM grid (cases/paper), then boxes of 64^3 and 128^3.
  const System systems[] = {
      {"paper settling 7x7x18, open top", {7, 7, 18}, {0.01599, 0.01599, 0.01574}, true},
      {"box 64^3, open top", {64, 64, 64}, {1.0, 1.0, 1.0}, true},
      {"box 64^3, closed (singular)", {64, 64, 64}, {1.0, 1.0, 1.0}, false},
      {"box 128^3, open top", {128, 128, 128}, {1.0, 1.0, 1.0}, true},
      {"box 128^3, closed (singular)", {128, 128, 128}, {1.0, 1.0, 1.0}, false},
  };
  {
    // hypre needs MPI: the first hypre solver initialises it (a plain run), once.
    const StencilMatrix tiny = projection_operator({4, 4, 4}, {1.0, 1.0, 1.0}, true);
    const auto start = std::chrono::steady_clock::now();
    make("hypre_pfmg_cg")->setup(tiny);
    std::printf("# MPI initialisation by the first hypre solver (once per run): %.0f ms\n", 1e3 * seconds_since(start));
  }
  std::printf("# tolerance %.1e (laden's normalised residual), %d repeats: min time and spread (max-min)/min\n",
              tolerance, repeat);
  std::printf("%-32s %-14s %10s %7s %12s %7s %6s %10s\n", "system", "solver", "setup_ms", "spread", "solve_ms",
              "spread", "iters", "residual");
  for (const System& s : systems) {
    const StencilMatrix A = projection_operator(s.n, s.h, s.open_top);
    const std::vector<double> b = divergence(A);
    for (const std::string name : {"multigrid_cg", "hypre_pfmg_cg", "hypre_smg_cg"}) {
      Stats setup, solve;
      SolveReport report;
      for (int r = -1; r < repeat; ++r) {  // r = -1: an untimed warm-up (first touch of the memory)
        auto solver = make(name);
        auto start = std::chrono::steady_clock::now();
        solver->setup(A);
        const double setup_time = seconds_since(start);
        std::vector<double> x(A.size(), 0.0);
        start = std::chrono::steady_clock::now();
        report = solver->solve(b, x, SolverControl{tolerance, 1000});
        if (r < 0) continue;
        setup.add(setup_time);
        solve.add(seconds_since(start));
      }
      std::printf("%-32s %-14s %10.2f %6.0f%% %12.2f %6.0f%% %6d %10.2e%s\n", s.label.c_str(), name.c_str(),
                  1e3 * setup.min, 100 * setup.spread(), 1e3 * solve.min, 100 * solve.spread(), report.iterations,
                  report.final_residual, report.converged ? "" : " NOT CONVERGED");
      std::fflush(stdout);
    }
  }
  return 0;
}
