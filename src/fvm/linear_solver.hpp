// Interface of the linear solvers behind the FVM (momentum Helmholtz systems
// and the pressure equation), chosen by name, so a library for MPI runs
// (hypre, hypre_struct_solver.hpp) plugs in without touching the solver.
//
// Convergence is judged on the normalised residual as OpenFOAM defines it,
//   sum|b - A x| / (sum|A x - A xbar| + sum|b - A xbar| + 1e-20),
// xbar the mean of the initial x, so a tolerance means the same thing here as
// in an OpenFOAM fvSolution (used by bench/fvm_vs_icofoam.sh).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "stencil_matrix.hpp"

namespace laden::fvm {

struct SolverControl {
  double tolerance = 1e-6;   // normalised residual to reach
  int max_iterations = 500;
  // > 0: normalise by this instead of the system's own factor (the pressure
  // projection passes the factor of the full-pressure system, as OpenFOAM has it).
  double norm_factor = 0.0;
};

struct SolveReport {
  int iterations = 0;
  double initial_residual = 0.0;
  double final_residual = 0.0;
  bool converged = false;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual std::string name() const = 0;
  // Called whenever the matrix changes; A must outlive the following solves.
  virtual void setup(const StencilMatrix& A) = 0;
  // Solves A x = b starting from x. For a singular (pure Neumann) A the mean
  // of b is removed first and x is returned with zero mean.
  virtual SolveReport solve(const std::vector<double>& b, std::vector<double>& x,
                            const SolverControl& control) = 0;
};

// Names: "multigrid_cg" (CG preconditioned by a geometric multigrid V-cycle,
// the default), "jacobi_cg", "eigen_cg_diagonal", "eigen_cg_ichol", and
// hypre's "hypre_pfmg_cg" (hypre_struct_solver.hpp).
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name);
std::vector<std::string> linear_solver_names();

// Normalisation factor of the residual (see above) and the residual itself.
// row_sum: StencilMatrix::row_sums of A.
double residual_norm_factor(const std::vector<double>& row_sum, const std::vector<double>& b,
                            const std::vector<double>& x, const std::vector<double>& Ax);
double l1_norm(const std::vector<double>& v);

}  // namespace laden::fvm
