// Preconditioned conjugate gradients on a StencilMatrix (Jacobi or multigrid
// preconditioner), with deterministic reductions and the normalised residual
// of linear_solver.hpp.
#pragma once
#include "linear_solver.hpp"
#include "preconditioner.hpp"

namespace laden::fvm {

class ConjugateGradientSolver final : public LinearSolver {
 public:
  ConjugateGradientSolver(std::string name, std::unique_ptr<Preconditioner> preconditioner)
      : name_(std::move(name)), preconditioner_(std::move(preconditioner)) {}
  std::string name() const override { return name_; }
  void setup(const StencilMatrix& A) override;
  SolveReport solve(const std::vector<double>& b, std::vector<double>& x,
                    const SolverControl& control) override;

 private:
  std::string name_;
  std::unique_ptr<Preconditioner> preconditioner_;
  const StencilMatrix* A_ = nullptr;
  bool singular_ = false;
  std::vector<double> r_, z_, p_, q_, rhs_, row_sum_;
};

}  // namespace laden::fvm
