#include "stencil_matrix.hpp"

#include "parallel.hpp"

#include <cmath>

namespace laden::fvm {

void StencilMatrix::resize(std::array<int, 3> dims, std::array<bool, 3> wrap) {
  n = dims;
  periodic = wrap;
  diag.assign(size(), 0.0);
  for (auto& c : coupling) c.assign(size(), 0.0);
}

void StencilMatrix::apply(const std::vector<double>& x, std::vector<double>& y) const {
  const int nx = n[0], ny = n[1], nz = n[2];
  const std::size_t sy = nx, sz = std::size_t(nx) * ny;
#pragma omp parallel for schedule(static) if (size() > parallel_threshold)
  for (int k = 0; k < nz; ++k) {
    const int km = k > 0 ? k - 1 : (periodic[2] ? nz - 1 : -1);
    const int kp = k < nz - 1 ? k + 1 : (periodic[2] ? 0 : -1);
    for (int j = 0; j < ny; ++j) {
      const int jm = j > 0 ? j - 1 : (periodic[1] ? ny - 1 : -1);
      const int jp = j < ny - 1 ? j + 1 : (periodic[1] ? 0 : -1);
      const std::size_t row = k * sz + j * sy;
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = row + i;
        double s = diag[c] * x[c];
        // x neighbours
        if (i + 1 < nx) s -= coupling[0][c] * x[c + 1];
        else if (periodic[0]) s -= coupling[0][c] * x[row];
        if (i > 0) s -= coupling[0][c - 1] * x[c - 1];
        else if (periodic[0]) s -= coupling[0][row + nx - 1] * x[row + nx - 1];
        // y neighbours
        if (jp >= 0) s -= coupling[1][c] * x[k * sz + jp * sy + i];
        if (jm >= 0) {
          const std::size_t m = k * sz + jm * sy + i;
          s -= coupling[1][m] * x[m];
        }
        // z neighbours
        if (kp >= 0) s -= coupling[2][c] * x[kp * sz + j * sy + i];
        if (km >= 0) {
          const std::size_t m = km * sz + j * sy + i;
          s -= coupling[2][m] * x[m];
        }
        y[c] = s;
      }
    }
  }
}

bool StencilMatrix::singular() const {
  const int nx = n[0], ny = n[1], nz = n[2];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = id(i, j, k);
        double off = coupling[0][c] + coupling[1][c] + coupling[2][c];
        off += (i > 0) ? coupling[0][c - 1] : (periodic[0] ? coupling[0][id(nx - 1, j, k)] : 0.0);
        off += (j > 0) ? coupling[1][id(i, j - 1, k)] : (periodic[1] ? coupling[1][id(i, ny - 1, k)] : 0.0);
        off += (k > 0) ? coupling[2][id(i, j, k - 1)] : (periodic[2] ? coupling[2][id(i, j, nz - 1)] : 0.0);
        if (diag[c] - off > 1e-12 * std::abs(diag[c])) return false;
      }
  return true;
}

Eigen::SparseMatrix<double, Eigen::RowMajor> StencilMatrix::to_sparse() const {
  using Triplet = Eigen::Triplet<double>;
  std::vector<Triplet> entries;
  entries.reserve(size() * 7);
  const int nx = n[0], ny = n[1], nz = n[2];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const auto c = static_cast<int>(id(i, j, k));
        entries.emplace_back(c, c, diag[c]);
        const int ip = i + 1 < nx ? i + 1 : (periodic[0] ? 0 : -1);
        const int jp = j + 1 < ny ? j + 1 : (periodic[1] ? 0 : -1);
        const int kp = k + 1 < nz ? k + 1 : (periodic[2] ? 0 : -1);
        const int nb[3] = {ip >= 0 ? int(id(ip, j, k)) : -1, jp >= 0 ? int(id(i, jp, k)) : -1,
                           kp >= 0 ? int(id(i, j, kp)) : -1};
        for (int a = 0; a < 3; ++a) {
          if (nb[a] < 0 || coupling[a][c] == 0.0) continue;
          if (nb[a] == c) {  // one cell along a periodic axis: couples with itself
            entries.emplace_back(c, c, -2.0 * coupling[a][c]);
            continue;
          }
          entries.emplace_back(c, nb[a], -coupling[a][c]);
          entries.emplace_back(nb[a], c, -coupling[a][c]);
        }
      }
  Eigen::SparseMatrix<double, Eigen::RowMajor> A(static_cast<int>(size()), static_cast<int>(size()));
  A.setFromTriplets(entries.begin(), entries.end());
  return A;
}

}  // namespace laden::fvm
