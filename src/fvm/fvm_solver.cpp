#include "fvm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "boundary_conditions.hpp"
#include "errors.hpp"
#include "fvm_workspace.hpp"
#include "inflow_profile.hpp"
#include "parallel.hpp"

namespace laden::fvm {

FvmSolver::FvmSolver(Grid grid, FvmSettings settings)
    : grid_(std::move(grid)), settings_(std::move(settings)), work_(std::make_unique<Workspace>()) {
  for (auto& u : state_.velocity) u = grid_.padded_field(0.0);
  state_.pressure = grid_.padded_field(0.0);
  state_.fluid_fraction = grid_.padded_field(1.0);
  state_.fluid_fraction_old = grid_.padded_field(1.0);
  for (auto& s : work_->source_explicit) s = grid_.padded_field(0.0);
  work_->source_implicit = grid_.padded_field(0.0);
  for (auto& m : work_->mass_flux) m = grid_.padded_field(0.0);
  for (auto& u : work_->velocity_star) u = grid_.padded_field(0.0);
  make_linear_solver(settings_.pressure_solver);  // validates the names early
  make_linear_solver(settings_.momentum_solver);
  update_inflow(0.0);
  impose_inflow(state_.velocity);
  fill_velocity_ghosts(grid_, state_.velocity);
  fill_scalar_ghosts(grid_, state_.pressure, ScalarGhost::pressure);
}

FvmSolver::~FvmSolver() = default;
FvmSolver::FvmSolver(FvmSolver&&) noexcept = default;

void FvmSolver::set_velocity(const std::function<Vec3(const Vec3&)>& field) {
  for (int a = 0; a < 3; ++a) {
    const int last = grid_.periodic(a) ? grid_.n(a) - 1 : grid_.n(a);
    for (int k = 0; k < grid_.n(2) + (a == 2 ? 1 : 0); ++k)
      for (int j = 0; j < grid_.n(1) + (a == 1 ? 1 : 0); ++j)
        for (int i = 0; i < grid_.n(0) + (a == 0 ? 1 : 0); ++i) {
          const int pos[3] = {i, j, k};
          if (pos[a] > last) continue;
          Vec3 x = grid_.cell_centre(i, j, k);
          x[a] -= 0.5 * grid_.h(a);
          state_.velocity[a][grid_.at(i, j, k)] = field(x)[a];
        }
  }
  impose_inflow(state_.velocity);
  fill_velocity_ghosts(grid_, state_.velocity);
}

void FvmSolver::set_pressure(const std::function<double(const Vec3&)>& field) {
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) state_.pressure[grid_.at(i, j, k)] = field(grid_.cell_centre(i, j, k));
  fill_scalar_ghosts(grid_, state_.pressure, ScalarGhost::pressure);
}

namespace {

// At the start (initialise) a field out of range is bad input; in a step
// (moving solids) the run has started and it is a numerical failure.
enum class FractionCheck { initial, in_step };

void check_fraction(const Grid& grid, std::span<const double> eps, double minimum, FractionCheck when,
                    double time) {
  if (eps.size() != grid.cell_count())
    throw std::logic_error(fmt::format("fvm: fluid fraction field has {} values; the grid has {} cells",
                                       eps.size(), grid.cell_count()));
  for (std::size_t c = 0; c < eps.size(); ++c) {
    if (eps[c] >= minimum && eps[c] <= 1.0 + 1e-12) continue;
    const int i = int(c % grid.n(0)), j = int((c / grid.n(0)) % grid.n(1)),
              k = int(c / (std::size_t(grid.n(0)) * grid.n(1)));
    const Vec3 x = grid.cell_centre(i, j, k);
    const std::string what =
        fmt::format("fvm: fluid fraction {:.6g} in cell ({}, {}, {}) at [{:.4g}, {:.4g}, {:.4g}] m is outside "
                    "[{}, 1]",
                    eps[c], i, j, k, x.x, x.y, x.z, minimum);
    if (when == FractionCheck::initial) throw InputError(what);
    throw NumericalError(fmt::format("t = {:.6g} s: {} (the solids packed more densely than the cells can hold; "
                                     "larger cells, fvm.cells, or fvm.porosity.mapping = \"smoothed\" spread them)",
                                     time, what));
  }
}

void scatter(const Grid& grid, std::span<const double> compact, std::vector<double>& padded) {
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) padded[grid.at(i, j, k)] = compact[grid.cell_id(i, j, k)];
  fill_scalar_ghosts(grid, padded, ScalarGhost::mirror);
}

}  // namespace

void FvmSolver::initialise_fluid_fraction(std::span<const double> eps) {
  check_fraction(grid_, eps, settings_.min_fluid_fraction, FractionCheck::initial, state_.time);
  scatter(grid_, eps, state_.fluid_fraction);
  state_.fluid_fraction_old = state_.fluid_fraction;
  state_.pending_fluid_fraction.clear();
  ++work_->fluid_fraction_version;
  if (has_inlet()) {  // the inlet's face velocity U_in / eps_f follows eps
    impose_inflow(state_.velocity);
    fill_velocity_ghosts(grid_, state_.velocity);
  }
}

bool FvmSolver::has_inlet() const {
  for (int f = 0; f < 6; ++f)
    if (grid_.face(f / 2, f % 2).kind == FaceKind::inlet) return true;
  return false;
}

void FvmSolver::update_inflow(double time) {
  for (int f = 0; f < 6; ++f) {
    const BoundaryFace& face = grid_.face(f / 2, f % 2);
    if (face.kind == FaceKind::inlet) grid_.set_inflow_velocity(f / 2, f % 2, inflow_velocity_at(face.inflow, time));
  }
}

double FvmSolver::inflow_face_velocity(int a, int side, std::size_t face) const {
  const auto& eps = state_.fluid_fraction;
  const double eps_f = 0.5 * (eps[face - grid_.stride(a)] + eps[face]);
  return grid_.face(a, side).inflow_velocity[a] / eps_f;  // eps_f u_f = U_in,a: the superficial flux
}

void FvmSolver::impose_inflow(std::array<std::vector<double>, 3>& velocity) const {
  for (int a = 0; a < 3; ++a) {
    if (grid_.periodic(a)) continue;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      if (grid_.face(a, side).kind != FaceKind::inlet) continue;
      for (int jc = 0; jc < grid_.n(c); ++jc)
        for (int jb = 0; jb < grid_.n(b); ++jb) {
          int pos[3];
          pos[a] = side == 0 ? 0 : grid_.n(a);
          pos[b] = jb;
          pos[c] = jc;
          const std::size_t q = grid_.at(pos[0], pos[1], pos[2]);
          velocity[a][q] = inflow_face_velocity(a, side, q);
        }
    }
  }
}

void FvmSolver::set_fluid_fraction(std::span<const double> eps) {
  check_fraction(grid_, eps, settings_.min_fluid_fraction, FractionCheck::in_step, state_.time);
  state_.pending_fluid_fraction.assign(eps.begin(), eps.end());
}

void FvmSolver::set_momentum_source(std::span<const Vec3> explicit_force_density,
                                    std::span<const double> implicit_coefficient) {
  const std::size_t n = grid_.cell_count();
  if ((!explicit_force_density.empty() && explicit_force_density.size() != n) ||
      (!implicit_coefficient.empty() && implicit_coefficient.size() != n))
    throw std::logic_error("FvmSolver::set_momentum_source: one value per cell expected");
  state_.source_explicit.assign(explicit_force_density.begin(), explicit_force_density.end());
  state_.source_implicit.assign(implicit_coefficient.begin(), implicit_coefficient.end());
  for (double k : state_.source_implicit)
    if (!(k >= 0.0)) throw NumericalError(fmt::format("fvm: t = {:.6g} s: implicit source coefficient {} < 0", state_.time, k));
  Workspace& w = *work_;
  std::vector<double> component(n, 0.0);
  for (int a = 0; a < 3; ++a) {
    for (std::size_t c = 0; c < n; ++c) component[c] = state_.source_explicit.empty() ? 0.0 : state_.source_explicit[c][a];
    scatter(grid_, component, w.source_explicit[a]);
  }
  if (state_.source_implicit.empty()) std::fill(component.begin(), component.end(), 0.0);
  else component = state_.source_implicit;
  scatter(grid_, component, w.source_implicit);
  w.has_implicit_source = std::any_of(component.begin(), component.end(), [](double k) { return k != 0.0; });
  ++w.source_version;
}

double FvmSolver::stable_time_step() const {
  const auto& u = state_.velocity;
  const std::array<int, 3> n = grid_.cells();
  double rate = deterministic_max(grid_.cell_count(), [&](std::size_t c) {
    const int i = int(c % n[0]), j = int((c / n[0]) % n[1]), k = int(c / (std::size_t(n[0]) * n[1]));
    const std::size_t q = grid_.at(i, j, k);
    double r = 0.0;
    for (int a = 0; a < 3; ++a)
      r += 0.5 * (std::abs(u[a][q]) + std::abs(u[a][q + grid_.stride(a)])) / grid_.h(a);
    return r;
  });
  const double h_min = std::min({grid_.h(0), grid_.h(1), grid_.h(2)});
  for (int f = 0; f < 6; ++f) rate = std::max(rate, norm(grid_.face(f / 2, f % 2).wall_velocity) / h_min);
  double dt = settings_.max_dt;
  if (rate > 0.0) dt = std::min(dt, settings_.courant / rate);
  else if (norm(settings_.gravity) > 0.0) dt = std::min(dt, std::sqrt(settings_.courant * h_min / norm(settings_.gravity)));
  if (state_.last_dt > 0.0) dt = std::min(dt, 1.2 * state_.last_dt);
  return dt;
}

void FvmSolver::advance(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw NumericalError(fmt::format("fvm: t = {:.6g} s: time step {} is not a positive number", state_.time, dt));
  Workspace& w = *work_;
  // eps^n <- eps; eps^{n+1} <- the pending field (moving particles), if any.
  state_.fluid_fraction_old = state_.fluid_fraction;
  if (!state_.pending_fluid_fraction.empty()) {
    scatter(grid_, state_.pending_fluid_fraction, state_.fluid_fraction);
    state_.pending_fluid_fraction.clear();
    ++w.fluid_fraction_version;
  }
  report_ = StepReport{};
  report_.dt = dt;
  update_inflow(state_.time + dt);  // backward Euler: the inflow of the new level
  predict_velocity(dt);
  project(dt);
  state_.time += dt;
  ++state_.steps;
  state_.last_dt = dt;
  report_.continuity_residual = continuity_residual_of(dt);
  check_fields(dt);
  count_unconverged_solves();
}

void FvmSolver::count_unconverged_solves() {
  static constexpr const char* equation[4] = {"momentum predictor of u_x", "momentum predictor of u_y",
                                              "momentum predictor of u_z", "pressure equation"};
  const SolveReport* solve[4] = {&report_.momentum[0], &report_.momentum[1], &report_.momentum[2],
                                 &report_.pressure};
  const SolverControl* control[4] = {&settings_.momentum, &settings_.momentum, &settings_.momentum,
                                     &settings_.pressure};
  report_.unconverged = 0;
  int worst = -1;
  for (int e = 0; e < 4; ++e) {
    if (solve[e]->converged) {
      consecutive_unconverged_[e] = 0;
      continue;
    }
    ++report_.unconverged;
    ++consecutive_unconverged_[e];
    unconverged_.last = fmt::format(
        "fvm: t = {:.6g} s: the {} did not converge: residual {:.3g} after {} iteration(s), tolerance {:.3g} ({} "
        "consecutive step(s))",
        state_.time, equation[e], solve[e]->final_residual, solve[e]->iterations, control[e]->tolerance,
        consecutive_unconverged_[e]);
    if (worst < 0 || consecutive_unconverged_[e] > consecutive_unconverged_[worst]) worst = e;
  }
  unconverged_.last_step = std::uint64_t(report_.unconverged);
  unconverged_.total += std::uint64_t(report_.unconverged);
  const int limit = settings_.max_unconverged_solves;
  if (limit <= 0 || worst < 0 || consecutive_unconverged_[worst] < limit) return;
  const bool pressure = worst == 3;
  throw NumericalError(fmt::format(
      "fvm: t = {:.6g} s: the {} did not converge in {} consecutive steps (fvm.max_unconverged_solves = {}): "
      "residual {:.3g} after {} iteration(s), tolerance {:.3g}; {}",
      state_.time, equation[worst], consecutive_unconverged_[worst], limit, solve[worst]->final_residual,
      solve[worst]->iterations, control[worst]->tolerance,
      pressure ? "raise fvm.pressure_max_iterations or fvm.pressure_tolerance, or lower fvm.courant"
               : "raise fvm.momentum_tolerance, or lower fvm.courant"));
}

void FvmSolver::check_fields(double dt) {
  const std::array<int, 3> n = grid_.cells();
  double worst = -1.0;
  std::array<int, 3> worst_cell{};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t q = grid_.at(i, j, k);
        if (!std::isfinite(state_.pressure[q]))
          throw NumericalError(fmt::format("fvm: t = {:.6g} s: pressure is {} in cell ({}, {}, {}) at [{:.4g}, {:.4g}, {:.4g}] m",
                                           state_.time, state_.pressure[q], i, j, k, grid_.cell_centre(i, j, k).x,
                                           grid_.cell_centre(i, j, k).y, grid_.cell_centre(i, j, k).z));
        double courant = 0.0;
        for (int a = 0; a < 3; ++a) {
          const double v = state_.velocity[a][q];
          if (!std::isfinite(v))
            throw NumericalError(fmt::format("fvm: t = {:.6g} s: velocity u_{} is {} on the low face of cell ({}, {}, {})",
                                             state_.time, "xyz"[a], v, i, j, k));
          courant += std::abs(v) * dt / grid_.h(a);
        }
        if (courant > worst) {
          worst = courant;
          worst_cell = {i, j, k};
        }
      }
  report_.courant = worst;
  if (worst > settings_.divergence_courant)
    throw NumericalError(fmt::format("fvm: t = {:.6g} s: the flow diverged: Courant number {:.3g} (limit {}) in cell "
                                     "({}, {}, {}), |u| = {:.4g} m/s",
                                     state_.time, worst, settings_.divergence_courant, worst_cell[0], worst_cell[1],
                                     worst_cell[2], norm(cell_velocity(worst_cell[0], worst_cell[1], worst_cell[2]))));
}

double FvmSolver::continuity_residual_of(double dt) const {
  const std::array<int, 3> n = grid_.cells();
  const auto& eps = state_.fluid_fraction;
  const auto& eps_old = state_.fluid_fraction_old;
  const auto& u_star = work_->velocity_star;
  const double V = grid_.cell_volume();
  double worst_residual = 0.0, worst_scale = 0.0;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t q = grid_.at(i, j, k);
        const double change = V * (eps[q] - eps_old[q]) / dt;
        double net = 0.0, scale = std::abs(change), scale_star = std::abs(change);
        for (int a = 0; a < 3; ++a) {
          const std::size_t s = grid_.stride(a);
          const double area = V / grid_.h(a);
          const double eps_hi = 0.5 * (eps[q] + eps[q + s]), eps_lo = 0.5 * (eps[q - s] + eps[q]);
          const double hi = area * eps_hi * state_.velocity[a][q + s];
          const double lo = area * eps_lo * state_.velocity[a][q];
          net += hi - lo;
          scale += std::abs(hi) + std::abs(lo);
          scale_star += area * (std::abs(eps_hi * u_star[a][q + s]) + std::abs(eps_lo * u_star[a][q]));
        }
        worst_residual = std::max(worst_residual, std::abs(change + net));
        worst_scale = std::max({worst_scale, scale, scale_star});
      }
  return worst_scale > 0.0 ? worst_residual / worst_scale : 0.0;
}

double FvmSolver::continuity_residual() const { return report_.continuity_residual; }

double FvmSolver::face_velocity(int a, int i, int j, int k) const { return state_.velocity[a][grid_.at(i, j, k)]; }

Vec3 FvmSolver::cell_velocity(int i, int j, int k) const {
  const std::size_t q = grid_.at(i, j, k);
  Vec3 v;
  for (int a = 0; a < 3; ++a) v[a] = 0.5 * (state_.velocity[a][q] + state_.velocity[a][q + grid_.stride(a)]);
  return v;
}

double FvmSolver::pressure(int i, int j, int k) const { return state_.pressure[grid_.at(i, j, k)]; }
double FvmSolver::fluid_fraction(int i, int j, int k) const { return state_.fluid_fraction[grid_.at(i, j, k)]; }

double FvmSolver::fluid_fraction_at(const Vec3& x) const {
  const auto c = grid_.cell_of(x);
  return fluid_fraction(c[0], c[1], c[2]);
}

Vec3 FvmSolver::velocity_at(const Vec3& x, VelocitySampling sampling) const {
  if (sampling == VelocitySampling::cell) {
    const auto c = grid_.cell_of(x);
    return cell_velocity(c[0], c[1], c[2]);
  }
  // Trilinear in each component's own staggered lattice; ghost values carry
  // the boundary conditions (wall velocity at a no-slip wall).
  Vec3 v;
  for (int a = 0; a < 3; ++a) {
    int base[3];
    double frac[3];
    for (int b = 0; b < 3; ++b) {
      double s = (x[b] - grid_.lo()[b]) / grid_.h(b) - (b == a ? 0.0 : 0.5);
      if (grid_.periodic(b)) s -= grid_.n(b) * std::floor(s / grid_.n(b));
      const double upper = b == a ? grid_.n(b) - 1e-9 : grid_.n(b) - 1e-9;
      s = std::clamp(s, -0.999999, upper);
      base[b] = static_cast<int>(std::floor(s));
      frac[b] = s - base[b];
    }
    double sum = 0.0;
    for (int dz = 0; dz < 2; ++dz)
      for (int dy = 0; dy < 2; ++dy)
        for (int dx = 0; dx < 2; ++dx) {
          const double weight = (dx ? frac[0] : 1 - frac[0]) * (dy ? frac[1] : 1 - frac[1]) * (dz ? frac[2] : 1 - frac[2]);
          sum += weight * state_.velocity[a][grid_.at(base[0] + dx, base[1] + dy, base[2] + dz)];
        }
    v[a] = sum;
  }
  return v;
}

Vec3 FvmSolver::mean_velocity() const {
  Vec3 sum;
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) sum += cell_velocity(i, j, k);
  return sum / double(grid_.cell_count());
}

Vec3 FvmSolver::mean_superficial_velocity() const {
  Vec3 sum;
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) sum += fluid_fraction(i, j, k) * cell_velocity(i, j, k);
  return sum / double(grid_.cell_count());
}

double FvmSolver::max_speed() const {
  double m = 0.0;
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) m = std::max(m, norm(cell_velocity(i, j, k)));
  return m;
}

double FvmSolver::kinetic_energy() const {
  double e = 0.0;
  for (int k = 0; k < grid_.n(2); ++k)
    for (int j = 0; j < grid_.n(1); ++j)
      for (int i = 0; i < grid_.n(0); ++i) e += fluid_fraction(i, j, k) * norm2(cell_velocity(i, j, k));
  return 0.5 * settings_.density * e * grid_.cell_volume();
}

void FvmSolver::restore(FlowState state) {
  const std::size_t padded = grid_.padded_size();
  bool ok = state.pressure.size() == padded && state.fluid_fraction.size() == padded &&
            state.fluid_fraction_old.size() == padded;
  for (const auto& u : state.velocity) ok = ok && u.size() == padded;
  if (!ok) throw InputError("fvm: checkpoint does not match the grid (fvm.cells or the domain changed)");
  // Compact, one value per cell, or empty (none pending): scattered on the next step.
  if (!state.pending_fluid_fraction.empty() && state.pending_fluid_fraction.size() != grid_.cell_count())
    throw InputError(fmt::format("fvm: checkpoint holds {} pending fluid fractions for {} cells; expected a "
                                 "checkpoint this program wrote",
                                 state.pending_fluid_fraction.size(), grid_.cell_count()));
  const std::vector<Vec3> source_explicit = state.source_explicit;
  const std::vector<double> source_implicit = state.source_implicit;
  state_ = std::move(state);
  set_momentum_source(source_explicit, source_implicit);
  ++work_->fluid_fraction_version;
  update_inflow(state_.time);
}

}  // namespace laden::fvm
