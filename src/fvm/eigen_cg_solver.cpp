#include "eigen_cg_solver.hpp"

#include <Eigen/IterativeLinearSolvers>

namespace laden::fvm {

struct EigenConjugateGradientSolver::Impl {
  Eigen::SparseMatrix<double> matrix;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::DiagonalPreconditioner<double>>
      diagonal;
  Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                           Eigen::IncompleteCholesky<double>>
      ichol;
};

EigenConjugateGradientSolver::EigenConjugateGradientSolver(bool incomplete_cholesky) : ichol_(incomplete_cholesky) {}
EigenConjugateGradientSolver::~EigenConjugateGradientSolver() = default;

void EigenConjugateGradientSolver::setup(const StencilMatrix& A) {
  A_ = &A;
  singular_ = A.singular();
  A.row_sums(row_sum_);
  impl_ = std::make_unique<Impl>();
  impl_->matrix = A.to_sparse();
  if (ichol_) impl_->ichol.compute(impl_->matrix);
  else impl_->diagonal.compute(impl_->matrix);
}

SolveReport EigenConjugateGradientSolver::solve(const std::vector<double>& b, std::vector<double>& x,
                                                const SolverControl& control) {
  const auto n = static_cast<Eigen::Index>(b.size());
  Eigen::VectorXd rhs = Eigen::Map<const Eigen::VectorXd>(b.data(), n);
  Eigen::Map<Eigen::VectorXd> solution(x.data(), n);
  if (singular_) {
    rhs.array() -= rhs.mean();
    solution.array() -= solution.mean();
  }
  std::vector<double> rhs_copy(rhs.data(), rhs.data() + n), Ax(b.size());
  A_->apply(x, Ax);
  const double factor =
      control.norm_factor > 0.0 ? control.norm_factor : residual_norm_factor(row_sum_, rhs_copy, x, Ax);
  auto normalised = [&] {
    A_->apply(x, Ax);
    double s = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) s += std::abs(rhs[i] - Ax[i]);
    return s / factor;
  };
  SolveReport report;
  report.initial_residual = normalised();
  Eigen::VectorXd guess = solution;
  Eigen::Index iterations = 0;
  if (ichol_) {
    impl_->ichol.setTolerance(control.tolerance);
    impl_->ichol.setMaxIterations(control.max_iterations);
    solution = impl_->ichol.solveWithGuess(rhs, guess);
    iterations = impl_->ichol.iterations();
    report.converged = impl_->ichol.info() == Eigen::Success;
  } else {
    impl_->diagonal.setTolerance(control.tolerance);
    impl_->diagonal.setMaxIterations(control.max_iterations);
    solution = impl_->diagonal.solveWithGuess(rhs, guess);
    iterations = impl_->diagonal.iterations();
    report.converged = impl_->diagonal.info() == Eigen::Success;
  }
  if (singular_) solution.array() -= solution.mean();
  report.iterations = static_cast<int>(iterations);
  report.final_residual = normalised();
  return report;
}

}  // namespace laden::fvm
