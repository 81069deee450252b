// Steps 2 and 3 of FvmSolver::advance: the pressure increment that makes the
// new velocity satisfy the discrete eq:continuity with variable eps,
//   -sum_f beta_f A_f / d_f (psi_nb - psi_c) = -[ sum_f A_f eps_f u*_f + V (eps^{n+1} - eps^n) / dt ]
// with beta_f = eps_f / (1 + dt K_f / (rho eps_f)) and psi = (dt / rho) phi,
// then eps_f u_f = eps_f u*_f - beta_f grad psi and p += rho psi / dt.
// Open faces and outlets hold psi = 0 half a cell away (fixed pressure); walls
// carry no flux, inlets their given flux (in the right-hand side, through u*).
// Without an implicit source the matrix depends on eps only and is reused
// (and its multigrid hierarchy) until eps changes.
#include <cmath>
#include <fmt/format.h>

#include "boundary_conditions.hpp"
#include "errors.hpp"
#include "fvm_workspace.hpp"
#include "parallel.hpp"

namespace laden::fvm {

void FvmSolver::project(double dt) {
  Workspace& w = *work_;
  const double rho = settings_.density, V = grid_.cell_volume();
  const auto& eps = state_.fluid_fraction;
  const auto& eps_old = state_.fluid_fraction_old;
  const auto& K = w.source_implicit;
  const std::array<int, 3> n = grid_.cells();
  const std::array<bool, 3> periodic{grid_.periodic(0), grid_.periodic(1), grid_.periodic(2)};

  // beta_f depends on dt only through an implicit source K.
  const bool rebuild = w.matrix_fraction_version != w.fluid_fraction_version ||
                       w.matrix_source_version != w.source_version ||
                       (w.has_implicit_source && w.matrix_dt != dt);
  if (rebuild || !w.pressure_solver) {
    // Face coefficients beta_f on every face (padded), walls zeroed below.
    for (int a = 0; a < 3; ++a) {
      const std::size_t s = grid_.stride(a);
      auto& beta = w.face_coefficient[a];
      beta.assign(grid_.padded_size(), 0.0);
      for (int k = 0; k <= n[2]; ++k)
        for (int j = 0; j <= n[1]; ++j)
          for (int i = 0; i <= n[0]; ++i) {
            const int pos[3] = {i, j, k};
            bool skip = false;
            for (int b = 0; b < 3; ++b)
              if (b != a && pos[b] == n[b]) skip = true;
            if (skip) continue;
            const std::size_t q = grid_.at(i, j, k);
            const double eps_f = 0.5 * (eps[q - s] + eps[q]);
            const double K_f = settings_.drag_share_source ? eps_f * 0.5 * (K[q - s] + K[q]) : 0.5 * (K[q - s] + K[q]);
            double value = eps_f / (1.0 + dt * K_f / (rho * eps_f));
            if (!periodic[a] && (pos[a] == 0 || pos[a] == n[a])) {
              const FaceKind kind = grid_.face(a, pos[a] == 0 ? 0 : 1).kind;
              if (!fixed_pressure(kind)) value = 0.0;  // walls and inlets: the flux is given
            }
            beta[q] = value;
          }
    }
    StencilMatrix& M = w.pressure_matrix;
    M.resize(n, periodic);
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i) {
          const std::size_t c = M.id(i, j, k);
          const std::size_t q = grid_.at(i, j, k);
          const int pos[3] = {i, j, k};
          double diag = 0.0;
          for (int a = 0; a < 3; ++a) {
            const std::size_t s = grid_.stride(a);
            const double area_over_h = V / (grid_.h(a) * grid_.h(a));
            const double lo = w.face_coefficient[a][q] * area_over_h;
            const double hi = w.face_coefficient[a][q + s] * area_over_h;
            if (periodic[a] || pos[a] + 1 < n[a]) {
              M.coupling[a][c] = hi;
              diag += hi;
            } else {
              diag += 2.0 * hi;  // open face (0 at a wall): psi = 0 at h/2
            }
            if (periodic[a] || pos[a] > 0) diag += lo;
            else diag += 2.0 * lo;
          }
          M.diag[c] = diag;
        }
    if (!w.pressure_solver) w.pressure_solver = make_linear_solver(settings_.pressure_solver);
    w.pressure_solver->setup(M);
    M.row_sums(w.pressure_row_sum);
    w.matrix_dt = dt;
    w.matrix_source_version = w.source_version;
    w.matrix_fraction_version = w.fluid_fraction_version;
  }

  // Right-hand side: minus the net outflow of eps u* and the eps change.
  const auto& us = w.velocity_star;
  w.pressure_rhs.resize(grid_.cell_count());
  w.pressure_solution.assign(grid_.cell_count(), 0.0);
#pragma omp parallel for schedule(static) if (grid_.cell_count() > parallel_threshold)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t q = grid_.at(i, j, k);
        double outflow = 0.0;
        for (int a = 0; a < 3; ++a) {
          const std::size_t s = grid_.stride(a);
          const double area = V / grid_.h(a);
          const double m_hi = 0.5 * (eps[q] + eps[q + s]) * us[a][q + s];
          const double m_lo = 0.5 * (eps[q - s] + eps[q]) * us[a][q];
          outflow += area * (m_hi - m_lo);
        }
        w.pressure_rhs[grid_.cell_id(i, j, k)] = -(outflow + V * (eps[q] - eps_old[q]) / dt);
      }
  add_outlet_increments(dt);

  SolverControl control = settings_.pressure;
  if (settings_.pressure_norm_full) {
    // Normalise as OpenFOAM does for the full pressure x = (dt / rho) p^{n+1}
    // started from x0 = (dt / rho) p^n: the same system shifted by M x0.
    const StencilMatrix& M = w.pressure_matrix;
    std::vector<double>& x0 = w.full_pressure, &Mx0 = w.full_pressure_image, &b_full = w.full_pressure_rhs;
    x0.resize(grid_.cell_count());
    Mx0.resize(grid_.cell_count());
    b_full.resize(grid_.cell_count());
    for (int k = 0; k < n[2]; ++k)
      for (int j = 0; j < n[1]; ++j)
        for (int i = 0; i < n[0]; ++i)
          x0[grid_.cell_id(i, j, k)] = dt / rho * state_.pressure[grid_.at(i, j, k)];
    M.apply(x0, Mx0);
    for (std::size_t c = 0; c < b_full.size(); ++c) b_full[c] = w.pressure_rhs[c] + Mx0[c];
    control.norm_factor = residual_norm_factor(w.pressure_row_sum, b_full, x0, Mx0);
  }
  report_.pressure = w.pressure_solver->solve(w.pressure_rhs, w.pressure_solution, control);
  if (!std::isfinite(report_.pressure.final_residual))
    throw NumericalError(fmt::format("fvm: t = {:.6g} s: pressure equation produced NaN (residual {})",
                                     state_.time, report_.pressure.final_residual));

  // psi on the padded grid, 0 at open faces, then the correction.
  auto& psi = w.pressure_increment;
  psi.assign(grid_.padded_size(), 0.0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) psi[grid_.at(i, j, k)] = w.pressure_solution[grid_.cell_id(i, j, k)];
  fill_scalar_ghosts(grid_, psi, ScalarGhost::increment);
  set_outlet_increment_ghosts(psi);

  for (int a = 0; a < 3; ++a) {
    const std::size_t s = grid_.stride(a);
    const double h = grid_.h(a);
    auto& u = state_.velocity[a];
    const auto& beta = w.face_coefficient[a];
    u = us[a];
    const int last = periodic[a] ? n[a] - 1 : n[a];
#pragma omp parallel for schedule(static) if (grid_.cell_count() > parallel_threshold)
    for (int k = 0; k < n[2] + (a == 2 ? 1 : 0); ++k)
      for (int j = 0; j < n[1] + (a == 1 ? 1 : 0); ++j)
        for (int i = 0; i < n[0] + (a == 0 ? 1 : 0); ++i) {
          const int pos[3] = {i, j, k};
          if (pos[a] > last) continue;
          const std::size_t q = grid_.at(i, j, k);
          if (beta[q] == 0.0) continue;  // wall face
          const double eps_f = 0.5 * (eps[q - s] + eps[q]);
          // The ghost of psi is -psi_in at an open face: (psi_in - ghost) / h = 2 psi_in / h;
          // 2 psi_f - psi_in at an outlet.
          u[q] -= beta[q] / eps_f * (psi[q] - psi[q - s]) / h;
        }
  }
  fill_velocity_ghosts(grid_, state_.velocity);

  auto& p = state_.pressure;
  const double scale = rho / dt;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t q = grid_.at(i, j, k);
        p[q] += scale * psi[q];
      }
  fill_scalar_ghosts(grid_, p, ScalarGhost::pressure);
}

// An outlet holds its pressure p_out: the increment on the face is
// psi_f = (dt / rho) (p_out - p^n_f), p^n_f extrapolated linearly from the two
// cells next to it (exact for the linear profile of a plug flow or a
// hydrostatic column), so the cells reach p_out whatever the initial pressure.
// An open face keeps psi_f = 0 (its pressure is the initial field's there).
// The Dirichlet value enters the row of the cell next to the face as
// 2 beta_f A_f / h psi_f (the ghost 2 psi_f - psi_in).
double FvmSolver::outlet_increment(int a, int side, std::size_t q_in, double dt) const {
  const std::size_t s = grid_.stride(a);
  const auto& p = state_.pressure;
  const std::size_t q_next = side == 0 ? q_in + s : q_in - s;
  const double p_face = p[q_in] + 0.5 * (p[q_in] - p[q_next]);
  return dt / settings_.density * (grid_.face(a, side).pressure - p_face);
}

template <class F>
void for_each_outlet_cell(const Grid& grid, F&& f) {
  for (int a = 0; a < 3; ++a) {
    if (grid.periodic(a)) continue;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      if (grid.face(a, side).kind != FaceKind::outlet) continue;
      for (int jc = 0; jc < grid.n(c); ++jc)
        for (int jb = 0; jb < grid.n(b); ++jb) {
          int pos[3];
          pos[a] = side == 0 ? 0 : grid.n(a) - 1;
          pos[b] = jb;
          pos[c] = jc;
          f(a, side, pos);
        }
    }
  }
}

void FvmSolver::add_outlet_increments(double dt) {
  Workspace& w = *work_;
  const double V = grid_.cell_volume();
  for_each_outlet_cell(grid_, [&](int a, int side, const int* pos) {
    const std::size_t q = grid_.at(pos[0], pos[1], pos[2]);
    const std::size_t face = side == 0 ? q : q + grid_.stride(a);
    const double coefficient = 2.0 * w.face_coefficient[a][face] * V / (grid_.h(a) * grid_.h(a));
    w.pressure_rhs[grid_.cell_id(pos[0], pos[1], pos[2])] += coefficient * outlet_increment(a, side, q, dt);
  });
  w.outlet_dt = dt;
}

void FvmSolver::set_outlet_increment_ghosts(std::vector<double>& psi) const {
  const double dt = work_->outlet_dt;
  for_each_outlet_cell(grid_, [&](int a, int side, const int* pos) {
    const std::size_t q = grid_.at(pos[0], pos[1], pos[2]);
    const std::size_t s = grid_.stride(a);
    const double psi_f = outlet_increment(a, side, q, dt);
    // Ghost layers 1 and 2 (the second only for stencils reaching it): 2 psi_f - inner.
    if (side == 0) {
      psi[q - s] = 2.0 * psi_f - psi[q];
      psi[q - 2 * s] = 2.0 * psi_f - psi[q + s];
    } else {
      psi[q + s] = 2.0 * psi_f - psi[q];
      psi[q + 2 * s] = 2.0 * psi_f - psi[q - s];
    }
  });
}

}  // namespace laden::fvm
