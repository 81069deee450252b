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
  const double* cx = coupling[0].data();
  const double* cy = coupling[1].data();
  const double* cz = coupling[2].data();
#pragma omp parallel for schedule(static) if (size() > parallel_threshold)
  for (int k = 0; k < nz; ++k) {
    const int km = k > 0 ? k - 1 : (periodic[2] ? nz - 1 : -1);
    const int kp = k < nz - 1 ? k + 1 : (periodic[2] ? 0 : -1);
    for (int j = 0; j < ny; ++j) {
      const int jm = j > 0 ? j - 1 : (periodic[1] ? ny - 1 : -1);
      const int jp = j < ny - 1 ? j + 1 : (periodic[1] ? 0 : -1);
      const std::size_t row = k * sz + j * sy;
      const double* xr = x.data() + row;
      double* yr = y.data() + row;
      const double* d = diag.data() + row;
      const double* c = cx + row;
      // Diagonal and x neighbours: interior cells first, then the two ends.
      for (int i = 1; i + 1 < nx; ++i) yr[i] = d[i] * xr[i] - c[i] * xr[i + 1] - c[i - 1] * xr[i - 1];
      if (nx == 1) {
        yr[0] = d[0] * xr[0] - (periodic[0] ? 2.0 * c[0] * xr[0] : 0.0);
      } else {
        yr[0] = d[0] * xr[0] - c[0] * xr[1] - (periodic[0] ? c[nx - 1] * xr[nx - 1] : 0.0);
        yr[nx - 1] = d[nx - 1] * xr[nx - 1] - c[nx - 2] * xr[nx - 2] - (periodic[0] ? c[nx - 1] * xr[0] : 0.0);
      }
      // y and z neighbours, one whole row at a time.
      if (jp >= 0) {
        const double* cc = cy + row;
        const double* xn = x.data() + k * sz + jp * sy;
        for (int i = 0; i < nx; ++i) yr[i] -= cc[i] * xn[i];
      }
      if (jm >= 0) {
        const std::size_t m = k * sz + jm * sy;
        const double* cc = cy + m;
        const double* xn = x.data() + m;
        for (int i = 0; i < nx; ++i) yr[i] -= cc[i] * xn[i];
      }
      if (kp >= 0) {
        const double* cc = cz + row;
        const double* xn = x.data() + kp * sz + j * sy;
        for (int i = 0; i < nx; ++i) yr[i] -= cc[i] * xn[i];
      }
      if (km >= 0) {
        const std::size_t m = km * sz + j * sy;
        const double* cc = cz + m;
        const double* xn = x.data() + m;
        for (int i = 0; i < nx; ++i) yr[i] -= cc[i] * xn[i];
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

void StencilMatrix::row_sums(std::vector<double>& out) const {
  // A 1 = diag - couplings on both sides; computed without a temporary.
  out = diag;
  const int nx = n[0], ny = n[1], nz = n[2];
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = id(i, j, k);
        const int nb[3] = {i + 1 < nx ? int(id(i + 1, j, k)) : (periodic[0] ? int(id(0, j, k)) : -1),
                           j + 1 < ny ? int(id(i, j + 1, k)) : (periodic[1] ? int(id(i, 0, k)) : -1),
                           k + 1 < nz ? int(id(i, j, k + 1)) : (periodic[2] ? int(id(i, j, 0)) : -1)};
        for (int a = 0; a < 3; ++a) {
          if (nb[a] < 0) continue;
          out[c] -= coupling[a][c];
          out[nb[a]] -= coupling[a][c];
        }
      }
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
