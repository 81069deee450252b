// Eigen's ConjugateGradient on the assembled sparse matrix, with a diagonal or
// an incomplete-Cholesky preconditioner: the library reference against which
// the multigrid solver is checked. Eigen stops on its own criterion,
// ||b - A x||_2 / ||b||_2 <= tolerance; the report gives the normalised residual.
#pragma once
#include "linear_solver.hpp"

namespace laden::fvm {

class EigenConjugateGradientSolver final : public LinearSolver {
 public:
  explicit EigenConjugateGradientSolver(bool incomplete_cholesky);
  ~EigenConjugateGradientSolver() override;
  std::string name() const override { return ichol_ ? "eigen_cg_ichol" : "eigen_cg_diagonal"; }
  void setup(const StencilMatrix& A) override;
  SolveReport solve(const std::vector<double>& b, std::vector<double>& x,
                    const SolverControl& control) override;

 private:
  struct Impl;
  bool ichol_;
  const StencilMatrix* A_ = nullptr;
  bool singular_ = false;
  std::vector<double> row_sum_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace laden::fvm
