// Symmetric 7-point operator on a structured box of unknowns, the form every
// FVM system here takes (momentum Helmholtz problems and the eps-weighted
// pressure equation):
//   (A x)_c = diag_c x_c - sum_axes [ coupling_a(c) x_{c+e_a} + coupling_a(c-e_a) x_{c-e_a} ]
// coupling_a(c) >= 0 couples c with its +a neighbour (wrapped on a periodic
// axis; must be 0 on the last layer of a bounded axis). Unknowns are compact,
// x fastest. Boundary contributions (Dirichlet faces) are folded into diag.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/SparseCore>

namespace laden::fvm {

struct StencilMatrix {
  std::array<int, 3> n{1, 1, 1};
  std::array<bool, 3> periodic{false, false, false};
  std::vector<double> diag;
  std::array<std::vector<double>, 3> coupling;

  void resize(std::array<int, 3> dims, std::array<bool, 3> wrap);
  std::size_t size() const { return std::size_t(n[0]) * n[1] * n[2]; }
  std::size_t id(int i, int j, int k) const { return (std::size_t(k) * n[1] + j) * n[0] + i; }

  // y = A x (OpenMP over z-planes).
  void apply(const std::vector<double>& x, std::vector<double>& y) const;
  // True when diag equals the sum of couplings everywhere (pure Neumann):
  // the constant vector is then in the null space.
  bool singular() const;
  // (A 1)_c: the Dirichlet part of each diagonal (0 for a pure Neumann row).
  void row_sums(std::vector<double>& out) const;
  Eigen::SparseMatrix<double, Eigen::RowMajor> to_sparse() const;
};

}  // namespace laden::fvm
