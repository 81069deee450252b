// Incompressible locally averaged Navier-Stokes, model A (paper, section
// "Mesh-based model"):
//   eq:continuity     d(eps)/dt + div(eps u) = 0                    (rho_f constant)
//   eq:fvm_momentum   d(rho eps u)/dt + div(rho eps u (x) u)
//                       = -eps grad p + div(eps tau) - f_int + rho eps g
// on a staggered Cartesian grid. One step (incremental projection):
//   1. momentum predictor: convection explicit with a TVD scheme, viscous
//      term div(eps mu grad u) and the implicit part K of the particle source
//      implicit (backward Euler), pressure gradient of the old step;
//   2. pressure increment phi from
//        div( eps^2 / (rho eps / dt + K) grad phi ) = div(eps u*) + (eps^{n+1} - eps^n) / dt,
//      which carries the variable eps and the d(eps)/dt term;
//   3. u = u* - eps / (rho eps / dt + K) grad phi, p += phi.
// After the step the discrete eq:continuity holds to the pressure tolerance.
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "convection_scheme.hpp"
#include "flow_state.hpp"
#include "grid.hpp"
#include "linear_solver.hpp"
#include "unconverged_solves.hpp"

namespace laden::fvm {

struct FvmSettings {
  double density = 1000.0;    // rho_f, kg/m^3
  double viscosity = 1.0e-3;  // mu, Pa s
  Vec3 gravity;               // m/s^2
  double courant = 0.3;       // target Courant number of stable_time_step()
  double max_dt = 1.0e30;     // s
  double min_fluid_fraction = 0.05;  // eps below this: InputError at the start, NumericalError in a step
  ConvectionScheme convection = ConvectionScheme::van_leer;
  std::string pressure_solver = "multigrid_cg";
  SolverControl pressure{1.0e-8, 1000};
  // Normalise the pressure residual as OpenFOAM does for the full pressure
  // (comparison runs); false: by the increment system itself (stricter).
  bool pressure_norm_full = false;
  std::string momentum_solver = "jacobi_cg";
  SolverControl momentum{1.0e-10, 1000};
  double divergence_courant = 20.0;  // a step whose Courant number exceeds this has diverged
  // NumericalError once one equation (a momentum component or the pressure) has
  // ended above its tolerance in this many consecutive steps; 0: only count them.
  int max_unconverged_solves = 3;
  // The coupling's momentum source per cell (set_momentum_source): false, the
  // face takes the mean S_f - K_f u_f of its two cells; true
  // (fvm.momentum_exchange = "drag_share"), the cells hold the drag share the
  // solids felt per volume, g (S = -g, on the fluid) and its K' = dg/du, and
  // the face takes eps_f [S_f - K'_f (u_f - u_f^n)]: in a steady state the
  // fluid's excess pressure gradient is then exactly the solids' drag share,
  // so the bed's pressure drop equals the drag the spheres feel.
  bool drag_share_source = false;
};

struct StepReport {
  double dt = 0.0;
  std::array<SolveReport, 3> momentum;
  SolveReport pressure;
  double continuity_residual = 0.0;  // relative, see FvmSolver::continuity_residual
  double courant = 0.0;              // max |u_a| dt / h_a after the step
  int unconverged = 0;               // solves of the step that ended above their tolerance
};

enum class VelocitySampling { cell, trilinear };

class FvmSolver {
 public:
  FvmSolver(Grid grid, FvmSettings settings);
  ~FvmSolver();
  FvmSolver(FvmSolver&&) noexcept;

  const Grid& grid() const { return grid_; }
  const FvmSettings& settings() const { return settings_; }
  double time() const { return state_.time; }
  std::uint64_t steps() const { return state_.steps; }

  // Initial conditions (face velocities sampled at the face centres).
  void set_velocity(const std::function<Vec3(const Vec3&)>& field);
  void set_pressure(const std::function<double(const Vec3&)>& field);
  // eps for both time levels (compact, one per cell); InputError if out of range.
  void initialise_fluid_fraction(std::span<const double> eps);
  // eps at the end of the coming step (moving particles); the current one
  // becomes eps^n of the d(eps)/dt term. NumericalError if out of range (the
  // solids packed below the floor during the run).
  void set_fluid_fraction(std::span<const double> eps);
  // Particle source per cell (compact): force density on the fluid
  // explicit - K u (N/m^3); this is -f_int of eq:fvm_momentum with the drag
  // split as in OpenFOAM's forceSuSp. Empty spans clear the source.
  void set_momentum_source(std::span<const Vec3> explicit_force_density,
                           std::span<const double> implicit_coefficient);

  // Largest dt with max |u_a| dt / h_a <= courant (and viscous-free limits), capped by max_dt.
  double stable_time_step() const;
  // One step; throws NumericalError naming time, cell and quantity on NaN or
  // divergence, and naming the equation once one has not converged in
  // settings().max_unconverged_solves consecutive steps.
  void advance(double dt);
  const StepReport& last_step() const { return report_; }
  // Solves that ended above their tolerance: in the last step, in all steps
  // since construction (not checkpointed: a restart counts afresh), the latest.
  const UnconvergedSolves& unconverged_solves() const { return unconverged_; }

  // Read access (cell indices without ghosts).
  double face_velocity(int component, int i, int j, int k) const;
  Vec3 cell_velocity(int i, int j, int k) const;
  double pressure(int i, int j, int k) const;
  double fluid_fraction(int i, int j, int k) const;
  Vec3 velocity_at(const Vec3& x, VelocitySampling sampling) const;
  // eps of the cell containing x (the paper's eps_i for a particle at x).
  double fluid_fraction_at(const Vec3& x) const;
  // max_c |V d(eps)/dt + sum_f A eps_f u_f| / max_c (sum_f A |eps_f u_f| + V |d(eps)/dt|)
  // for the last step (0 before the first); the scale is the larger of the terms
  // after the projection and before it (with u*, what the projection balanced), so a
  // step that brings the flow to rest (no eps change: the displacement flow stops)
  // is not measured against round-off.

  double continuity_residual() const;
  Vec3 mean_velocity() const;             // cell-volume average of u
  Vec3 mean_superficial_velocity() const; // cell-volume average of eps u
  double max_speed() const;               // max over cells of |u| at centres
  double kinetic_energy() const;          // sum 0.5 rho eps |u|^2 V, J

  const FlowState& state() const { return state_; }
  void restore(FlowState state);  // from a checkpoint; sizes must match the grid

 private:
  struct Workspace;
  void assemble_momentum(int component, double dt);
  void predict_velocity(double dt);
  void project(double dt);
  void compute_mass_fluxes();
  void check_fields(double dt);
  void count_unconverged_solves();
  double continuity_residual_of(double dt) const;
  // The normal velocity U_in,a / eps_f on an inlet's boundary face (padded index
  // face) with the current eps, and every inlet face of a velocity field set so.
  double inflow_face_velocity(int a, int side, std::size_t face) const;
  void impose_inflow(std::array<std::vector<double>, 3>& velocity) const;
  void update_inflow(double time);  // each inlet's superficial velocity at time
  bool has_inlet() const;
  // The outlet's pressure in the increment equation (pressure_projection.cpp).
  double outlet_increment(int a, int side, std::size_t q_in, double dt) const;
  void add_outlet_increments(double dt);
  void set_outlet_increment_ghosts(std::vector<double>& psi) const;

  Grid grid_;
  FvmSettings settings_;
  FlowState state_;
  StepReport report_;
  UnconvergedSolves unconverged_;
  std::array<int, 4> consecutive_unconverged_{};  // per equation: u_x, u_y, u_z, pressure
  std::unique_ptr<Workspace> work_;
};

}  // namespace laden::fvm
