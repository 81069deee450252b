// Step 1 of FvmSolver::advance: the momentum predictor of eq:fvm_momentum on
// the staggered control volume of each face-normal velocity component,
// multiplied through by the cell volume V so the matrix is symmetric:
//   V (rho eps_f^{n+1} / dt + K_f) u* - V div(eps mu grad u*)
//     = V [ rho eps_f^n u^n / dt - div(rho eps u u)^n + eps_f^{n+1} (rho g - grad p^n) + S_f
//           + div(eps mu ((grad u)^T - 2/3 div u I))^n ]
// Walls enter through ghost values (no-slip: u_ghost = 2 u_wall - u); an inlet
// as a no-slip wall moving with the inflow, its face carrying U_in / eps_f.
#include <fmt/format.h>

#include "parallel.hpp"
#include "boundary_conditions.hpp"
#include "errors.hpp"
#include "fvm_workspace.hpp"

namespace laden::fvm {

void FvmSolver::compute_mass_fluxes() {
  const auto& eps = state_.fluid_fraction_old;
  for (int b = 0; b < 3; ++b) {
    const std::size_t s = grid_.stride(b);
    const auto& u = state_.velocity[b];
    auto& m = work_->mass_flux[b];
    const std::size_t n = grid_.padded_size();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
    for (std::size_t q = s; q < n; ++q) m[q] = 0.5 * (eps[q - s] + eps[q]) * u[q];
  }
}

void FvmSolver::assemble_momentum(int a, double dt) {
  Workspace& w = *work_;
  const ComponentLayout layout = component_layout(grid_, a);
  StencilMatrix& A = w.momentum_matrix[a];
  if (A.size() != layout.count() || A.n != layout.dims) A.resize(layout.dims, layout.periodic);
  std::vector<double>& rhs = w.momentum_rhs[a];
  rhs.assign(layout.count(), 0.0);
  std::vector<double>& guess = w.momentum_solution[a];
  guess.resize(layout.count());

  const double rho = settings_.density, mu = settings_.viscosity, V = grid_.cell_volume();
  const double g = settings_.gravity[a];
  const ConvectionScheme scheme = settings_.convection;
  const auto& eps = state_.fluid_fraction;
  const auto& eps_old = state_.fluid_fraction_old;
  const auto& old_velocity = state_.velocity;
  const auto& u = old_velocity[a];
  const auto& p = state_.pressure;
  const auto& K = w.source_implicit;
  const auto& S = w.source_explicit[a];
  const std::size_t sa = grid_.stride(a);
  const double ha = grid_.h(a);
  const int na = grid_.n(a);
  const bool bounded_a = !grid_.periodic(a);
  const FaceKind lo_a = grid_.face(a, 0).kind, hi_a = grid_.face(a, 1).kind;
  std::vector<double>& base_diag = w.momentum_base_diag;
  base_diag.resize(layout.count());

#pragma omp parallel for schedule(static) if (layout.count() > parallel_threshold)
  for (int k = 0; k < layout.dims[2]; ++k) {
    for (int j = 0; j < layout.dims[1]; ++j) {
      for (int i = 0; i < layout.dims[0]; ++i) {
        int pos[3] = {i + layout.offset[0], j + layout.offset[1], k + layout.offset[2]};
        const std::size_t c = (std::size_t(k) * layout.dims[1] + j) * layout.dims[0] + i;
        const std::size_t q = grid_.at(pos[0], pos[1], pos[2]);
        const std::size_t L = q - sa, R = q;
        const double eps_f = 0.5 * (eps[L] + eps[R]);
        const double eps_f_old = 0.5 * (eps_old[L] + eps_old[R]);
        const bool drag_share = settings_.drag_share_source;  // fvm_solver.hpp: eps_f [S_f - K'_f (u - u^n)]
        const double K_f = drag_share ? eps_f * 0.5 * (K[L] + K[R]) : 0.5 * (K[L] + K[R]);
        double diag = V * (rho * eps_f / dt + K_f);
        double convection = 0.0;
        double boundary_rhs = 0.0;
        const int fa = pos[a];
        for (int b = 0; b < 3; ++b) {
          const std::size_t t = grid_.stride(b);
          const auto& m = w.mass_flux[b];
          const double hb = grid_.h(b);
          if (b == a) {
            const double f_hi = 0.5 * (m[q] + m[q + t]);
            const double f_lo = 0.5 * (m[q - t] + m[q]);
            const double v_hi = convected_value(scheme, f_hi, u[q - t], u[q], u[q + t], u[q + 2 * t]);
            const double v_lo = convected_value(scheme, f_lo, u[q - 2 * t], u[q - t], u[q], u[q + t]);
            convection += (f_hi * v_hi - f_lo * v_lo) / hb;
            // Viscous coupling along a crosses cell centres R (up) and L (down).
            const double d_hi = mu * eps[R] * V / (ha * ha);
            const double d_lo = mu * eps[L] * V / (ha * ha);
            A.coupling[a][c] = 0.0;
            if (!bounded_a) {
              A.coupling[a][c] = d_hi;
            } else {
              // Boundary face: u = 0 at a wall, the inflow at an inlet; none at fixed pressure.
              if (fa + 1 < na) {
                A.coupling[a][c] = d_hi;
              } else if (!fixed_pressure(hi_a)) {
                diag += d_hi;
                if (hi_a == FaceKind::inlet) boundary_rhs += d_hi * inflow_face_velocity(a, 1, q + sa);
              }
              if (fa - 1 == 0 && !fixed_pressure(lo_a)) {
                diag += d_lo;
                if (lo_a == FaceKind::inlet) boundary_rhs += d_lo * inflow_face_velocity(a, 0, q - sa);
              }
            }
          } else {
            const double f_hi = 0.5 * (m[L + t] + m[R + t]);
            const double f_lo = 0.5 * (m[L] + m[R]);
            double v_hi = convected_value(scheme, f_hi, u[q - t], u[q], u[q + t], u[q + 2 * t]);
            double v_lo = convected_value(scheme, f_lo, u[q - 2 * t], u[q - t], u[q], u[q + t]);
            // Fluid entering through an inlet or an outlet carries the face's tangential
            // velocity (the inflow's; 0 at an outlet), not the ghost's extrapolation.
            if (!grid_.periodic(b)) {
              const BoundaryFace& face_hi = grid_.face(b, 1);
              const BoundaryFace& face_lo = grid_.face(b, 0);
              if (pos[b] + 1 == grid_.n(b) && f_hi < 0.0 &&
                  (face_hi.kind == FaceKind::inlet || face_hi.kind == FaceKind::outlet))
                v_hi = face_hi.kind == FaceKind::inlet ? face_hi.inflow_velocity[a] : 0.0;
              if (pos[b] == 0 && f_lo > 0.0 && (face_lo.kind == FaceKind::inlet || face_lo.kind == FaceKind::outlet))
                v_lo = face_lo.kind == FaceKind::inlet ? face_lo.inflow_velocity[a] : 0.0;
            }
            convection += (f_hi * v_hi - f_lo * v_lo) / hb;
            const double e_hi = 0.25 * (eps[L] + eps[R] + eps[L + t] + eps[R + t]);
            const double d_hi = mu * e_hi * V / (hb * hb);
            A.coupling[b][c] = 0.0;
            if (grid_.periodic(b) || pos[b] + 1 < grid_.n(b)) {
              A.coupling[b][c] = d_hi;
            } else if (grid_.face(b, 1).imposes_tangential_velocity()) {
              diag += 2.0 * d_hi;
              boundary_rhs += 2.0 * d_hi * grid_.face(b, 1).tangential_velocity()[a];
            } else if (grid_.face(b, 1).kind == FaceKind::outlet &&
                       outlet_backflow(grid_, old_velocity, a, b, 1, q, pos[a])) {
              diag += 2.0 * d_hi;  // fluid coming back in: no tangential velocity on the face
            }
            if (!grid_.periodic(b) && pos[b] == 0) {
              const BoundaryFace& face_lo = grid_.face(b, 0);
              const bool dirichlet = face_lo.imposes_tangential_velocity() ||
                                     (face_lo.kind == FaceKind::outlet &&
                                      outlet_backflow(grid_, old_velocity, a, b, 0, q, pos[a]));
              if (dirichlet) {
                const double e_lo = 0.25 * (eps[L] + eps[R] + eps[L - t] + eps[R - t]);
                const double d_lo = mu * e_lo * V / (hb * hb);
                diag += 2.0 * d_lo;
                if (face_lo.imposes_tangential_velocity())
                  boundary_rhs += 2.0 * d_lo * face_lo.tangential_velocity()[a];
              }
            }
          }
        }
        // Explicit rest of div(eps tau) (eq:fvm_momentum), tau = mu (grad u + grad u^T - 2/3 div u I):
        // d/da(eps mu (du_a/da - 2/3 div u)) + sum_{b != a} d/db(eps mu du_b/da). It vanishes for
        // uniform eps and a divergence-free field; where eps varies, div u = -(Deps/Dt)/eps does not.
        double viscous_transpose = 0.0;
        {
          auto divergence = [&](std::size_t cell) {
            double d = 0.0;
            for (int b = 0; b < 3; ++b) d += (old_velocity[b][cell + grid_.stride(b)] - old_velocity[b][cell]) / grid_.h(b);
            return d;
          };
          const double du_R = (u[q + sa] - u[q]) / ha, du_L = (u[q] - u[q - sa]) / ha;
          viscous_transpose += mu * (eps[R] * (du_R - 2.0 / 3.0 * divergence(R)) -
                                     eps[L] * (du_L - 2.0 / 3.0 * divergence(L))) / ha;
          for (int b = 0; b < 3; ++b) {
            if (b == a) continue;
            const std::size_t t = grid_.stride(b);
            const auto& ub = old_velocity[b];
            const double e_hi = 0.25 * (eps[L] + eps[R] + eps[L + t] + eps[R + t]);
            const double e_lo = 0.25 * (eps[L] + eps[R] + eps[L - t] + eps[R - t]);
            const double g_hi = (ub[R + t] - ub[L + t]) / ha;  // d u_b / d a on the edge above
            const double g_lo = (ub[R] - ub[L]) / ha;          // and below
            viscous_transpose += mu * (e_hi * g_hi - e_lo * g_lo) / grid_.h(b);
          }
        }
        const double grad_p = (p[R] - p[L]) / ha;
        const double S_f = drag_share ? eps_f * 0.5 * (S[L] + S[R]) + K_f * u[q] : 0.5 * (S[L] + S[R]);
        rhs[c] = V * (rho * eps_f_old * u[q] / dt - rho * convection + eps_f * (rho * g - grad_p) + S_f +
                      viscous_transpose) +
                 boundary_rhs;
        base_diag[c] = diag;
        guess[c] = u[q];
      }
    }
  }
  // Diagonal: the local part plus every coupling of the row (both sides).
  const auto& d = layout.dims;
#pragma omp parallel for schedule(static) if (layout.count() > parallel_threshold)
  for (int k = 0; k < d[2]; ++k)
    for (int j = 0; j < d[1]; ++j)
      for (int i = 0; i < d[0]; ++i) {
        const std::size_t c = A.id(i, j, k);
        double sum = A.coupling[0][c] + A.coupling[1][c] + A.coupling[2][c];
        sum += i > 0 ? A.coupling[0][c - 1] : (layout.periodic[0] ? A.coupling[0][A.id(d[0] - 1, j, k)] : 0.0);
        sum += j > 0 ? A.coupling[1][A.id(i, j - 1, k)] : (layout.periodic[1] ? A.coupling[1][A.id(i, d[1] - 1, k)] : 0.0);
        sum += k > 0 ? A.coupling[2][A.id(i, j, k - 1)] : (layout.periodic[2] ? A.coupling[2][A.id(i, j, d[2] - 1)] : 0.0);
        A.diag[c] = base_diag[c] + sum;
      }
}

void FvmSolver::predict_velocity(double dt) {
  Workspace& w = *work_;
  compute_mass_fluxes();
  for (int a = 0; a < 3; ++a) assemble_momentum(a, dt);
  for (int a = 0; a < 3; ++a) {
    if (!w.momentum_solver[a]) w.momentum_solver[a] = make_linear_solver(settings_.momentum_solver);
    w.momentum_solver[a]->setup(w.momentum_matrix[a]);
    report_.momentum[a] = w.momentum_solver[a]->solve(w.momentum_rhs[a], w.momentum_solution[a], settings_.momentum);
    if (!std::isfinite(report_.momentum[a].final_residual))
      throw NumericalError(fmt::format("fvm: t = {:.6g} s: momentum predictor of u_{} produced NaN", state_.time,
                                       "xyz"[a]));
    // Scatter u* into the padded array; boundary faces after the loop.
    const ComponentLayout layout = component_layout(grid_, a);
    auto& us = w.velocity_star[a];
    us = state_.velocity[a];
    const auto& x = w.momentum_solution[a];
    for (int k = 0; k < layout.dims[2]; ++k)
      for (int j = 0; j < layout.dims[1]; ++j)
        for (int i = 0; i < layout.dims[0]; ++i)
          us[grid_.at(i + layout.offset[0], j + layout.offset[1], k + layout.offset[2])] =
              x[(std::size_t(k) * layout.dims[1] + j) * layout.dims[0] + i];
    // Open faces and outlets: zero normal gradient of u*, which the projection
    // then corrects; inlets: the inflow (its flux eps_f u = U_in); walls: 0.
    if (!grid_.periodic(a)) {
      const int na = grid_.n(a);
      const int b = (a + 1) % 3, c = (a + 2) % 3;
      for (int jc = 0; jc < grid_.n(c); ++jc)
        for (int jb = 0; jb < grid_.n(b); ++jb) {
          int lo[3], hi[3], lo_in[3], hi_in[3];
          lo[b] = hi[b] = lo_in[b] = hi_in[b] = jb;
          lo[c] = hi[c] = lo_in[c] = hi_in[c] = jc;
          lo[a] = 0; lo_in[a] = 1; hi[a] = na; hi_in[a] = na - 1;
          const std::size_t ql = grid_.at(lo[0], lo[1], lo[2]), qh = grid_.at(hi[0], hi[1], hi[2]);
          const FaceKind lo_kind = grid_.face(a, 0).kind, hi_kind = grid_.face(a, 1).kind;
          us[ql] = fixed_pressure(lo_kind)        ? us[grid_.at(lo_in[0], lo_in[1], lo_in[2])]
                   : lo_kind == FaceKind::inlet ? inflow_face_velocity(a, 0, ql)
                                                : 0.0;
          us[qh] = fixed_pressure(hi_kind)        ? us[grid_.at(hi_in[0], hi_in[1], hi_in[2])]
                   : hi_kind == FaceKind::inlet ? inflow_face_velocity(a, 1, qh)
                                                : 0.0;
        }
    }
  }
  fill_velocity_ghosts(grid_, w.velocity_star);
}

}  // namespace laden::fvm
