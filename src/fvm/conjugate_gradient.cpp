#include "conjugate_gradient.hpp"

#include <cmath>

#include "parallel.hpp"

namespace laden::fvm {

namespace {

void remove_mean(std::vector<double>& v) {
  const double mean = deterministic_sum(v.size(), [&](std::size_t i) { return v[i]; }) / double(v.size());
#pragma omp parallel for schedule(static) if (v.size() > parallel_threshold)
  for (std::size_t i = 0; i < v.size(); ++i) v[i] -= mean;
}

}  // namespace

double l1_norm(const std::vector<double>& v) {
  return deterministic_sum(v.size(), [&](std::size_t i) { return std::abs(v[i]); });
}

double residual_norm_factor(const std::vector<double>& row_sum, const std::vector<double>& b,
                            const std::vector<double>& x, const std::vector<double>& Ax) {
  const std::size_t n = b.size();
  const double xbar = deterministic_sum(n, [&](std::size_t i) { return x[i]; }) / double(n);
  // A xbar = xbar * row sum; the row sum is the Dirichlet part of the diagonal.
  return deterministic_sum(n, [&](std::size_t i) {
           const double axbar = xbar * row_sum[i];
           return std::abs(Ax[i] - axbar) + std::abs(b[i] - axbar);
         }) + 1e-20;
}

void ConjugateGradientSolver::setup(const StencilMatrix& A) {
  A_ = &A;
  singular_ = A.singular();
  A.row_sums(row_sum_);
  preconditioner_->setup(A);
  const std::size_t n = A.size();
  // Overwritten before use: resize only (no clearing pass each setup).
  r_.resize(n);
  z_.resize(n);
  p_.resize(n);
  q_.resize(n);
  rhs_.resize(n);
}

SolveReport ConjugateGradientSolver::solve(const std::vector<double>& b, std::vector<double>& x,
                                           const SolverControl& control) {
  const StencilMatrix& A = *A_;
  const std::size_t n = A.size();
  rhs_ = b;
  if (singular_) {
    remove_mean(rhs_);
    remove_mean(x);
  }
  A.apply(x, q_);
  const double norm_factor =
      control.norm_factor > 0.0 ? control.norm_factor : residual_norm_factor(row_sum_, rhs_, x, q_);
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (std::size_t i = 0; i < n; ++i) r_[i] = rhs_[i] - q_[i];

  SolveReport report;
  double residual = l1_norm(r_) / norm_factor;
  report.initial_residual = residual;
  report.final_residual = residual;
  if (residual <= control.tolerance) {
    report.converged = true;
    return report;
  }
  preconditioner_->apply(r_, z_);
  if (singular_) remove_mean(z_);
  p_ = z_;
  double rz = deterministic_sum(n, [&](std::size_t i) { return r_[i] * z_[i]; });
  for (int it = 1; it <= control.max_iterations; ++it) {
    A.apply(p_, q_);
    const double pq = deterministic_sum(n, [&](std::size_t i) { return p_[i] * q_[i]; });
    if (!(pq > 0.0)) break;  // breakdown: residual already at round-off
    const double alpha = rz / pq;
    residual = deterministic_for_sum(n, [&](std::size_t i) {
                 x[i] += alpha * p_[i];
                 r_[i] -= alpha * q_[i];
                 return std::abs(r_[i]);
               }) /
               norm_factor;
    report.iterations = it;
    report.final_residual = residual;
    if (!std::isfinite(residual)) break;
    if (residual <= control.tolerance) {
      report.converged = true;
      break;
    }
    preconditioner_->apply(r_, z_);
    if (singular_) remove_mean(z_);
    const double rz_next = deterministic_sum(n, [&](std::size_t i) { return r_[i] * z_[i]; });
    const double beta = rz_next / rz;
    rz = rz_next;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (std::size_t i = 0; i < n; ++i) p_[i] = z_[i] + beta * p_[i];
  }
  if (singular_) remove_mean(x);
  return report;
}

void JacobiPreconditioner::setup(const StencilMatrix& A) {
  inverse_diag_.resize(A.size());
  for (std::size_t i = 0; i < A.size(); ++i) inverse_diag_[i] = A.diag[i] != 0.0 ? 1.0 / A.diag[i] : 0.0;
}

void JacobiPreconditioner::apply(const std::vector<double>& r, std::vector<double>& z) {
  const std::size_t n = r.size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (std::size_t i = 0; i < n; ++i) z[i] = r[i] * inverse_diag_[i];
}

}  // namespace laden::fvm
