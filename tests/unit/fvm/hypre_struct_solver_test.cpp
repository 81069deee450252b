// hypre's structured solvers (hypre_struct_solver.hpp) against a manufactured
// Poisson solution and against multigrid_cg.
//
// -lap u = f on the unit cube, cell-centred 7-point operator scaled as the
// pressure projection's (coupling V / h^2 per face), u = 0 half a cell beyond a
// Dirichlet face (the centre gains 2 V / h^2, as an open face in
// pressure_projection.cpp). The truncation error of this discretisation is
// O(h^2) (LeVeque, "Finite Difference Methods for ODEs and PDEs", 2007, sec.
// 2.5 and 3.2, and the boundary closure at h/2, sec. 2.12), so halving h
// divides the error by about 4.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hypre_struct_solver.hpp"
#include "linear_solver.hpp"

namespace laden::fvm {
namespace {

constexpr double pi = std::numbers::pi;

struct Problem {
  StencilMatrix A;
  std::vector<double> b, exact;
};

// bounded axes are Dirichlet (u = 0) when dirichlet, otherwise closed (zero
// flux); periodic axes wrap.
Problem poisson(int cells, std::array<bool, 3> periodic, bool dirichlet, double (*u)(double, double, double),
                double (*f)(double, double, double)) {
  Problem p;
  const double h = 1.0 / cells, V = h * h * h, w = V / (h * h);
  p.A.resize({cells, cells, cells}, periodic);
  p.b.resize(p.A.size());
  p.exact.resize(p.A.size());
  for (int k = 0; k < cells; ++k)
    for (int j = 0; j < cells; ++j)
      for (int i = 0; i < cells; ++i) {
        const std::size_t c = p.A.id(i, j, k);
        const int pos[3] = {i, j, k};
        double diag = 0.0;
        for (int a = 0; a < 3; ++a) {
          for (int side : {0, 1}) {
            const bool inside = periodic[a] || (side == 0 ? pos[a] > 0 : pos[a] + 1 < cells);
            if (inside) diag += w;
            else if (dirichlet) diag += 2.0 * w;
          }
          if (periodic[a] || pos[a] + 1 < cells) p.A.coupling[a][c] = w;
        }
        p.A.diag[c] = diag;
        const double x = (i + 0.5) * h, y = (j + 0.5) * h, z = (k + 0.5) * h;
        p.b[c] = V * f(x, y, z);
        p.exact[c] = u(x, y, z);
      }
  return p;
}

// u = sin(pi x) sin(pi y) sin(pi z): zero on every face, -lap u = 3 pi^2 u.
double sines(double x, double y, double z) { return std::sin(pi * x) * std::sin(pi * y) * std::sin(pi * z); }
double sines_source(double x, double y, double z) { return 3.0 * pi * pi * sines(x, y, z); }
// u = cos(2 pi x) cos(2 pi y) cos(pi z): periodic in x and y, zero flux at
// z = 0 and 1, zero mean; -lap u = 9 pi^2 u.
double cosines(double x, double y, double z) {
  return std::cos(2.0 * pi * x) * std::cos(2.0 * pi * y) * std::cos(pi * z);
}
double cosines_source(double x, double y, double z) { return 9.0 * pi * pi * cosines(x, y, z); }

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// hypre_smg_cg is not in the registry (singular systems, below); built here.
std::unique_ptr<LinearSolver> make_solver(const std::string& name) {
  if (name == "hypre_smg_cg") return std::make_unique<HypreStructSolver>(name, StructPreconditioner::smg);
  return make_linear_solver(name);
}

std::vector<double> solve_with(const std::string& name, const Problem& p, double tolerance, SolveReport* out = nullptr) {
  auto solver = make_solver(name);
  solver->setup(p.A);
  std::vector<double> x(p.A.size(), 0.0);
  const SolveReport report = solver->solve(p.b, x, SolverControl{tolerance, 500});
  EXPECT_TRUE(report.converged) << name << ": residual " << report.final_residual;
  EXPECT_LE(report.final_residual, tolerance) << name;
  if (out) *out = report;
  return x;
}

const std::vector<std::string> hypre_names{"hypre_pfmg_cg", "hypre_smg_cg"};

TEST(HypreStructSolver, DirichletSinesConvergeAtSecondOrder) {
  for (const auto& name : hypre_names) {
    double error[2];
    int index = 0;
    for (int cells : {16, 32}) {
      const Problem p = poisson(cells, {false, false, false}, true, sines, sines_source);
      SolveReport report;
      const auto x = solve_with(name, p, 1e-10, &report);
      error[index++] = max_difference(x, p.exact);
      std::printf("%s %d^3: %d iterations, max error %.3e\n", name.c_str(), cells, report.iterations,
                  error[index - 1]);
    }
    // Second order: about 1/4 per halving of h. The bound at 16^3 (1% of the
    // amplitude 1) only says the solution is the discretisation's: a wrong
    // operator or a solve stopped early is off by O(1) and keeps no ratio.
    EXPECT_LT(error[0], 0.01) << name;
    EXPECT_GT(error[1] / error[0], 0.2) << name;
    EXPECT_LT(error[1] / error[0], 0.3) << name;
  }
}

TEST(HypreStructSolver, SingularPeriodicNeumannGivesTheZeroMeanSolution) {
  for (const auto& name : hypre_names) {
    double error[2];
    int index = 0;
    for (int cells : {16, 32}) {
      Problem p = poisson(cells, {true, true, false}, false, cosines, cosines_source);
      ASSERT_TRUE(p.A.singular());
      for (double& v : p.b) v += 0.01;  // inconsistent: the solver removes the mean of b
      auto solver = make_solver(name);
      solver->setup(p.A);
      std::vector<double> x(p.A.size(), 1.0);
      const SolveReport report = solver->solve(p.b, x, SolverControl{1e-10, 500});
      EXPECT_TRUE(report.converged) << name;
      double mean = 0.0;
      for (double v : x) mean += v / double(x.size());
      EXPECT_NEAR(mean, 0.0, 1e-12) << name;
      error[index++] = max_difference(x, p.exact);
      std::printf("%s %d^3 singular: %d iterations, max error %.3e\n", name.c_str(), cells, report.iterations,
                  error[index - 1]);
    }
    EXPECT_LT(error[0], 0.05) << name;
    EXPECT_GT(error[1] / error[0], 0.2) << name;
    EXPECT_LT(error[1] / error[0], 0.3) << name;
  }
}

TEST(HypreStructSolver, AgreesWithMultigridCg) {
  // Uneven sizes and a non-power-of-two periodic axis.
  Problem p = poisson(20, {false, true, false}, true, sines, sines_source);
  for (double& v : p.b) v *= 1.0 + 0.3 * std::sin(37.0 * v);  // a rougher right-hand side
  const double tolerance = 1e-9;
  const auto reference = solve_with("multigrid_cg", p, tolerance);
  for (const auto& name : hypre_names) {
    const auto x = solve_with(name, p, tolerance);
    // Both residuals are below tol in laden's norm; the solutions then differ
    // by about tol times the solution's scale (a few condition numbers).
    EXPECT_LT(max_difference(x, reference), 1e-6 * max_abs(reference)) << name;
  }
}

TEST(HypreStructSolver, MeetsLadensToleranceNotHypres) {
  const Problem p = poisson(24, {false, false, false}, true, sines, sines_source);
  for (const auto& name : hypre_names)
    for (double tolerance : {1e-3, 1e-6, 1e-9}) {
      SolveReport report;
      solve_with(name, p, tolerance, &report);
      EXPECT_LE(report.final_residual, tolerance) << name;
      // Not far below either: one V-cycle gains about a decade, so a solve
      // that stops within a few iterations of the target lands above tol / 100.
      EXPECT_GT(report.final_residual, tolerance / 100.0) << name;
    }
}

TEST(HypreStructSolver, ReusesTheGridAcrossSetupsOfNewValues) {
  Problem p = poisson(12, {false, false, true}, true, sines, sines_source);
  HypreStructSolver solver("hypre_pfmg_cg", StructPreconditioner::pfmg);
  for (double scale : {1.0, 3.0}) {
    for (double& d : p.A.diag) d *= scale;
    for (auto& coupling : p.A.coupling)
      for (double& value : coupling) value *= scale;
    solver.setup(p.A);
    std::vector<double> x(p.A.size(), 0.0);
    const SolveReport report = solver.solve(p.b, x, SolverControl{1e-10, 200});
    EXPECT_TRUE(report.converged);
    std::vector<double> Ax(x.size());
    p.A.apply(x, Ax);
    EXPECT_LT(max_difference(Ax, p.b), 1e-8 * max_abs(p.b));
  }
}

TEST(HypreStructSolver, ABlockOutsideTheGridIsRefused) {
  const Problem p = poisson(8, {false, false, false}, true, sines, sines_source);
  HypreStructSolver solver("hypre_pfmg_cg", StructPreconditioner::pfmg, StructBlock{{4, 0, 0}, {8, 8, 8}, false});
  EXPECT_THROW(solver.setup(p.A), std::logic_error);
}

}  // namespace
}  // namespace laden::fvm
