// Off-diagonal part of one row of a StencilMatrix, sum_nb coupling * x_nb,
// shared by the smoothers (internal header of the linear solvers).
#pragma once
#include "stencil_matrix.hpp"

namespace laden::fvm {

struct StencilRow {
  const StencilMatrix& A;
  std::size_t sy, sz;
  explicit StencilRow(const StencilMatrix& m) : A(m), sy(m.n[0]), sz(std::size_t(m.n[0]) * m.n[1]) {}

  double off_diagonal(const std::vector<double>& x, int i, int j, int k, std::size_t c) const {
    const int nx = A.n[0], ny = A.n[1], nz = A.n[2];
    double s = 0.0;
    if (i + 1 < nx) s += A.coupling[0][c] * x[c + 1];
    else if (A.periodic[0]) s += A.coupling[0][c] * x[c + 1 - nx];
    if (i > 0) s += A.coupling[0][c - 1] * x[c - 1];
    else if (A.periodic[0]) s += A.coupling[0][c + nx - 1] * x[c + nx - 1];
    if (j + 1 < ny) s += A.coupling[1][c] * x[c + sy];
    else if (A.periodic[1]) s += A.coupling[1][c] * x[c + sy - ny * sy];
    if (j > 0) s += A.coupling[1][c - sy] * x[c - sy];
    else if (A.periodic[1]) { const std::size_t m = c + (ny - 1) * sy; s += A.coupling[1][m] * x[m]; }
    if (k + 1 < nz) s += A.coupling[2][c] * x[c + sz];
    else if (A.periodic[2]) s += A.coupling[2][c] * x[c + sz - nz * sz];
    if (k > 0) s += A.coupling[2][c - sz] * x[c - sz];
    else if (A.periodic[2]) { const std::size_t m = c + (nz - 1) * sz; s += A.coupling[2][m] * x[m]; }
    return s;
  }
};

}  // namespace laden::fvm
