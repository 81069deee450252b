#include "multigrid_preconditioner.hpp"

#include <algorithm>

#include "parallel.hpp"
#include "stencil_row.hpp"

namespace laden::fvm {

namespace {

constexpr double jacobi_weight = 0.8;

bool odd_periodic_axis(const StencilMatrix& A) {
  for (int a = 0; a < 3; ++a)
    if (A.periodic[a] && A.n[a] > 1 && A.n[a] % 2 == 1) return true;
  return false;
}

// Half the Galerkin product P^T A P for piecewise-constant P (see header).
StencilMatrix coarsen(const StencilMatrix& fine, std::vector<std::size_t>& parent) {
  std::array<int, 3> nc;
  for (int a = 0; a < 3; ++a) nc[a] = fine.n[a] > 1 ? (fine.n[a] + 1) / 2 : 1;
  StencilMatrix coarse;
  coarse.resize(nc, fine.periodic);
  parent.resize(fine.size());
  for (int k = 0; k < fine.n[2]; ++k)
    for (int j = 0; j < fine.n[1]; ++j)
      for (int i = 0; i < fine.n[0]; ++i) {
        const std::size_t f = fine.id(i, j, k);
        const int ci[3] = {fine.n[0] > 1 ? i / 2 : 0, fine.n[1] > 1 ? j / 2 : 0, fine.n[2] > 1 ? k / 2 : 0};
        const std::size_t I = coarse.id(ci[0], ci[1], ci[2]);
        parent[f] = I;
        coarse.diag[I] += 0.5 * fine.diag[f];
        const int fi[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          const double c = fine.coupling[a][f];
          if (c == 0.0) continue;
          int next = fi[a] + 1;
          if (next == fine.n[a]) next = 0;  // only reached on a periodic axis
          const int cnext = fine.n[a] > 1 ? next / 2 : 0;
          if (cnext == ci[a]) coarse.diag[I] -= c;  // internal face: 0.5 * (2 c)
          else coarse.coupling[a][I] += 0.5 * c;
        }
      }
  return coarse;
}

}  // namespace

void MultigridPreconditioner::setup(const StencilMatrix& A) {
  levels_.clear();
  levels_.emplace_back();
  levels_[0].A = A;
  while (true) {
    Level& L = levels_.back();
    const std::size_t n = L.A.size();
    L.x.assign(n, 0.0);
    L.b.assign(n, 0.0);
    L.r.assign(n, 0.0);
    L.inverse_diag.resize(n);
    for (std::size_t c = 0; c < n; ++c) L.inverse_diag[c] = L.A.diag[c] != 0.0 ? 1.0 / L.A.diag[c] : 0.0;
    L.red_black = !odd_periodic_axis(L.A);
    const bool can_coarsen = L.A.n[0] > 1 || L.A.n[1] > 1 || L.A.n[2] > 1;
    if (n <= coarsest_size_ || !can_coarsen) break;
    std::vector<std::size_t> parent;
    StencilMatrix coarse = coarsen(L.A, parent);
    levels_.back().parent = std::move(parent);
    levels_.emplace_back();
    levels_.back().A = std::move(coarse);
  }
  // Dense Cholesky of the coarsest operator; a singular (pure Neumann) one is
  // made definite with a rank-one term that leaves zero-mean solutions intact.
  const StencilMatrix& C = levels_.back().A;
  Eigen::MatrixXd dense = Eigen::MatrixXd(C.to_sparse());
  coarse_singular_ = C.singular();
  if (coarse_singular_) {
    const double alpha = dense.diagonal().mean() / static_cast<double>(C.size());
    dense.array() += alpha;
  }
  coarse_factor_.compute(dense);
}

void MultigridPreconditioner::apply(const std::vector<double>& r, std::vector<double>& z) {
  Level& top = levels_[0];
  std::copy(r.begin(), r.end(), top.b.begin());
  cycle(0);
  std::copy(top.x.begin(), top.x.end(), z.begin());
}

void MultigridPreconditioner::residual(Level& L) {
  L.A.apply(L.x, L.r);
  const std::size_t n = L.r.size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (std::size_t c = 0; c < n; ++c) L.r[c] = L.b[c] - L.r[c];
}

void MultigridPreconditioner::smooth(Level& L, bool forward) {
  const StencilMatrix& A = L.A;
  const int nx = A.n[0], ny = A.n[1], nz = A.n[2];
  if (!L.red_black) {
    for (int s = 0; s < sweeps_; ++s) {
      residual(L);
      for (std::size_t c = 0; c < L.x.size(); ++c) L.x[c] += jacobi_weight * L.r[c] * L.inverse_diag[c];
    }
    return;
  }
  const StencilRow row(A);
  for (int s = 0; s < sweeps_; ++s) {
    for (int pass = 0; pass < 2; ++pass) {
      const int colour = forward ? pass : 1 - pass;
#pragma omp parallel for schedule(static) if (A.size() > parallel_threshold)
      for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j) {
          const std::size_t base = A.id(0, j, k);
          for (int i = (colour + j + k) & 1; i < nx; i += 2) {
            const std::size_t c = base + i;
            L.x[c] = (L.b[c] + row.off_diagonal(L.x, i, j, k, c)) * L.inverse_diag[c];
          }
        }
    }
  }
}

void MultigridPreconditioner::cycle(std::size_t level) {
  Level& L = levels_[level];
  if (level + 1 == levels_.size()) {
    Eigen::Map<const Eigen::VectorXd> b(L.b.data(), static_cast<Eigen::Index>(L.b.size()));
    Eigen::Map<Eigen::VectorXd> x(L.x.data(), static_cast<Eigen::Index>(L.x.size()));
    if (coarse_singular_) {
      Eigen::VectorXd centred = b.array() - b.mean();
      x = coarse_factor_.solve(centred);
    } else {
      x = coarse_factor_.solve(b);
    }
    return;
  }
  std::fill(L.x.begin(), L.x.end(), 0.0);
  smooth(L, true);
  residual(L);
  Level& C = levels_[level + 1];
  std::fill(C.b.begin(), C.b.end(), 0.0);
  for (std::size_t f = 0; f < L.r.size(); ++f) C.b[L.parent[f]] += L.r[f];
  cycle(level + 1);
  const std::size_t n = L.x.size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (std::size_t f = 0; f < n; ++f) L.x[f] += C.x[L.parent[f]];
  smooth(L, false);
}

}  // namespace laden::fvm
