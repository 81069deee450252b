#include "hypre_struct_solver.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include <HYPRE_struct_ls.h>
#include <fmt/format.h>
#include <mpi.h>

namespace laden::fvm {

namespace {

void finalise_mpi_at_exit() {
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (!finalised) MPI_Finalize();
}

// hypre needs MPI initialised even on MPI_COMM_SELF; under mpirun the
// program's MpiSession has done it, otherwise this does, once per process
// (MPI itself keeps the state), and finalises at exit.
void ensure_mpi() {
  int initialised = 0, finalised = 0;
  MPI_Initialized(&initialised);
  MPI_Finalized(&finalised);
  if (finalised) throw std::logic_error("hypre solver used after MPI_Finalize");
  if (initialised) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("hypre solver: MPI_Init_thread failed");
  std::atexit(finalise_mpi_at_exit);
}

void check(HYPRE_Int code, const char* call) {
  if (code == 0) return;
  char message[256] = {0};
  HYPRE_DescribeError(code, message);
  HYPRE_ClearAllErrors();
  throw std::runtime_error(fmt::format("hypre: {} failed: {}", call, message));
}

void remove_mean(std::vector<double>& v) {
  double sum = 0.0;
  for (double value : v) sum += value;
  const double mean = sum / double(v.size());
  for (double& value : v) value -= mean;
}

// The preconditioner as PCG calls it: one V-cycle, then, for a singular
// system, its output made mean-free (over every rank of the block's
// communicator), as multigrid_cg does with z; without this the V-cycle's
// constant grows from cycle to cycle until CG stagnates.
struct ProjectedCycle {
  StructPreconditioner kind = StructPreconditioner::pfmg;
  HYPRE_StructSolver cycle = nullptr;
  bool project = false;
  MPI_Comm comm = MPI_COMM_SELF;
  int lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  std::vector<double> buffer;
};

HYPRE_Int projected_setup(HYPRE_StructSolver data, HYPRE_StructMatrix A, HYPRE_StructVector b, HYPRE_StructVector x) {
  auto* p = reinterpret_cast<ProjectedCycle*>(data);
  return p->kind == StructPreconditioner::pfmg ? HYPRE_StructPFMGSetup(p->cycle, A, b, x)
                                                : HYPRE_StructSMGSetup(p->cycle, A, b, x);
}

HYPRE_Int projected_solve(HYPRE_StructSolver data, HYPRE_StructMatrix A, HYPRE_StructVector b, HYPRE_StructVector x) {
  auto* p = reinterpret_cast<ProjectedCycle*>(data);
  const HYPRE_Int code = p->kind == StructPreconditioner::pfmg ? HYPRE_StructPFMGSolve(p->cycle, A, b, x)
                                                                : HYPRE_StructSMGSolve(p->cycle, A, b, x);
  if (!p->project) return code;
  HYPRE_StructVectorGetBoxValues(x, p->lower, p->upper, p->buffer.data());
  double local[2] = {0.0, double(p->buffer.size())}, global[2] = {0.0, 0.0};
  for (double v : p->buffer) local[0] += v;
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, p->comm);
  const double mean = global[0] / global[1];
  for (double& v : p->buffer) v -= mean;
  HYPRE_StructVectorSetBoxValues(x, p->lower, p->upper, p->buffer.data());
  return code;
}

}  // namespace

struct HypreStructSolver::Impl {
  MPI_Comm comm = MPI_COMM_SELF;
  std::array<int, 3> n{0, 0, 0};
  std::array<int, 3> lower{0, 0, 0}, upper{0, 0, 0};
  std::array<int, 3> period{0, 0, 0};
  HYPRE_StructGrid grid = nullptr;
  HYPRE_StructStencil stencil = nullptr;
  HYPRE_StructMatrix matrix = nullptr;
  HYPRE_StructVector rhs = nullptr, solution = nullptr;
  HYPRE_StructSolver pcg = nullptr, preconditioner = nullptr;
  StructPreconditioner kind = StructPreconditioner::pfmg;
  ProjectedCycle projected;
  std::vector<double> values;

  ~Impl() {
    release_solver();
    if (matrix) HYPRE_StructMatrixDestroy(matrix);
    if (rhs) HYPRE_StructVectorDestroy(rhs);
    if (solution) HYPRE_StructVectorDestroy(solution);
    if (stencil) HYPRE_StructStencilDestroy(stencil);
    if (grid) HYPRE_StructGridDestroy(grid);
  }

  void release_solver() {
    if (pcg) HYPRE_StructPCGDestroy(pcg);
    if (preconditioner) {
      if (kind == StructPreconditioner::pfmg) HYPRE_StructPFMGDestroy(preconditioner);
      else HYPRE_StructSMGDestroy(preconditioner);
    }
    pcg = preconditioner = nullptr;
  }

  // The grid, the stencil (centre, +x, +y, +z) and the two vectors.
  void build_grid() {
    check(HYPRE_StructGridCreate(comm, 3, &grid), "HYPRE_StructGridCreate");
    check(HYPRE_StructGridSetExtents(grid, lower.data(), upper.data()), "HYPRE_StructGridSetExtents");
    check(HYPRE_StructGridSetPeriodic(grid, period.data()), "HYPRE_StructGridSetPeriodic");
    check(HYPRE_StructGridAssemble(grid), "HYPRE_StructGridAssemble");
    check(HYPRE_StructStencilCreate(3, 4, &stencil), "HYPRE_StructStencilCreate");
    int offsets[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int e = 0; e < 4; ++e)
      check(HYPRE_StructStencilSetElement(stencil, e, offsets[e]), "HYPRE_StructStencilSetElement");
    for (HYPRE_StructVector* v : {&rhs, &solution}) {
      check(HYPRE_StructVectorCreate(comm, grid, v), "HYPRE_StructVectorCreate");
      check(HYPRE_StructVectorInitialize(*v), "HYPRE_StructVectorInitialize");
      check(HYPRE_StructVectorAssemble(*v), "HYPRE_StructVectorAssemble");
    }
  }

  void build_matrix(const StencilMatrix& A) {
    if (matrix) HYPRE_StructMatrixDestroy(matrix);
    matrix = nullptr;
    check(HYPRE_StructMatrixCreate(comm, grid, stencil, &matrix), "HYPRE_StructMatrixCreate");
    check(HYPRE_StructMatrixSetSymmetric(matrix, 1), "HYPRE_StructMatrixSetSymmetric");
    check(HYPRE_StructMatrixInitialize(matrix), "HYPRE_StructMatrixInitialize");
    // hypre's entries are the negated couplings; an axis of one cell that
    // wraps onto itself couples a cell with itself: folded into the centre.
    const std::size_t cells = A.size();
    values.resize(4 * cells);
    for (std::size_t c = 0; c < cells; ++c) {
      double centre = A.diag[c];
      for (int a = 0; a < 3; ++a) {
        const bool self_wrap = A.periodic[a] && A.n[a] == 1 && period[a] == 0;
        if (self_wrap) centre -= 2.0 * A.coupling[a][c];
        values[4 * c + 1 + a] = self_wrap ? 0.0 : -A.coupling[a][c];
      }
      values[4 * c] = centre;
    }
    int entries[4] = {0, 1, 2, 3};
    check(HYPRE_StructMatrixSetBoxValues(matrix, lower.data(), upper.data(), 4, entries, values.data()),
          "HYPRE_StructMatrixSetBoxValues");
    check(HYPRE_StructMatrixAssemble(matrix), "HYPRE_StructMatrixAssemble");
  }

  // PCG with one V-cycle of PFMG or SMG from a zero guess as its preconditioner.
  void build_solver(bool singular) {
    release_solver();
    projected.kind = kind;
    projected.project = singular;
    projected.comm = comm;
    for (int a = 0; a < 3; ++a) {
      projected.lower[a] = lower[a];
      projected.upper[a] = upper[a];
    }
    projected.buffer.resize(std::size_t(n[0]) * n[1] * n[2]);
    check(HYPRE_StructPCGCreate(comm, &pcg), "HYPRE_StructPCGCreate");
    HYPRE_StructPCGSetTol(pcg, 0.0);  // stopped by the absolute tolerance of each solve
    HYPRE_StructPCGSetTwoNorm(pcg, 1);
    HYPRE_StructPCGSetRelChange(pcg, 0);
    HYPRE_StructPCGSetPrintLevel(pcg, 0);
    HYPRE_StructPCGSetLogging(pcg, 0);
    if (kind == StructPreconditioner::pfmg) {
      check(HYPRE_StructPFMGCreate(comm, &preconditioner), "HYPRE_StructPFMGCreate");
      HYPRE_StructPFMGSetMaxIter(preconditioner, 1);
      HYPRE_StructPFMGSetTol(preconditioner, 0.0);
      HYPRE_StructPFMGSetZeroGuess(preconditioner);
      HYPRE_StructPFMGSetRelaxType(preconditioner, 2);  // symmetric red-black Gauss-Seidel: an SPD cycle
      HYPRE_StructPFMGSetRAPType(preconditioner, 0);    // Galerkin coarse operators
      HYPRE_StructPFMGSetNumPreRelax(preconditioner, 1);
      HYPRE_StructPFMGSetNumPostRelax(preconditioner, 1);
      // Smooth on every level: hypre's default skips some, 15 instead of 12
      // iterations on the 64^3 systems of bench/fvm_pressure_solvers.sh;
      // 2 sweeps (8 iterations) cost more than they save there.
      HYPRE_StructPFMGSetSkipRelax(preconditioner, 0);

    } else {
      check(HYPRE_StructSMGCreate(comm, &preconditioner), "HYPRE_StructSMGCreate");
      HYPRE_StructSMGSetMemoryUse(preconditioner, 0);
      HYPRE_StructSMGSetMaxIter(preconditioner, 1);
      HYPRE_StructSMGSetTol(preconditioner, 0.0);
      HYPRE_StructSMGSetZeroGuess(preconditioner);
      HYPRE_StructSMGSetNumPreRelax(preconditioner, 1);
      HYPRE_StructSMGSetNumPostRelax(preconditioner, 1);
    }
    projected.cycle = preconditioner;
    HYPRE_StructPCGSetPrecond(pcg, projected_solve, projected_setup, reinterpret_cast<HYPRE_StructSolver>(&projected));
    check(HYPRE_StructPCGSetup(pcg, matrix, rhs, solution), "HYPRE_StructPCGSetup");
  }
};

HypreStructSolver::HypreStructSolver(std::string name, StructPreconditioner preconditioner, StructBlock block)
    : name_(std::move(name)), preconditioner_(preconditioner), block_(block) {}

HypreStructSolver::~HypreStructSolver() = default;

void HypreStructSolver::setup(const StencilMatrix& A) {
  ensure_mpi();
  A_ = &A;
  singular_ = A.singular();
  A.row_sums(row_sum_);
  std::array<int, 3> lower = block_.lower, upper{}, period{};
  for (int a = 0; a < 3; ++a) {
    const int global = block_.global_cells[a] > 0 ? block_.global_cells[a] : A.n[a];
    upper[a] = lower[a] + A.n[a] - 1;
    if (lower[a] < 0 || upper[a] >= global)
      throw std::logic_error(fmt::format("hypre solver: block [{}, {}] outside the grid of {} cells along axis {}",
                                         lower[a], upper[a], global, a));
    // hypre's period is the global extent; a wrap of one cell is folded into the centre.
    period[a] = A.periodic[a] && global > 1 ? global : 0;
  }
  const bool same_grid = impl_ && impl_->n == A.n && impl_->lower == lower && impl_->period == period;
  if (!same_grid) {
    impl_ = std::make_unique<Impl>();
    impl_->comm = block_.across_ranks ? MPI_COMM_WORLD : MPI_COMM_SELF;
    impl_->kind = preconditioner_;
    impl_->n = A.n;
    impl_->lower = lower;
    impl_->upper = upper;
    impl_->period = period;
    impl_->build_grid();
  }
  impl_->build_matrix(A);
  impl_->build_solver(singular_);
  rhs_.resize(A.size());
  Ax_.resize(A.size());
}

SolveReport HypreStructSolver::solve(const std::vector<double>& b, std::vector<double>& x,
                                     const SolverControl& control) {
  if (!A_) throw std::logic_error("hypre solver: solve before setup");
  const StencilMatrix& A = *A_;
  const std::size_t n = A.size();
  rhs_ = b;
  if (singular_) {
    remove_mean(rhs_);
    remove_mean(x);
  }
  A.apply(x, Ax_);
  const double norm_factor =
      control.norm_factor > 0.0 ? control.norm_factor : residual_norm_factor(row_sum_, rhs_, x, Ax_);
  // laden's residual of the true r = b - A x, and the shape |r|_2 / |r|_1.
  auto measure = [&](double& shape) {
    A.apply(x, Ax_);
    double l1 = 0.0, l2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double r = rhs_[i] - Ax_[i];
      l1 += std::abs(r);
      l2 += r * r;
    }
    shape = l1 > 0.0 ? std::sqrt(l2) / l1 : 0.0;
    return l1 / norm_factor;
  };

  SolveReport report;
  double shape = 0.0;
  double residual = measure(shape);
  report.initial_residual = report.final_residual = residual;
  if (residual <= control.tolerance) {
    report.converged = true;
    return report;
  }
  Impl& h = *impl_;
  int lower[3] = {h.lower[0], h.lower[1], h.lower[2]}, upper[3] = {h.upper[0], h.upper[1], h.upper[2]};
  check(HYPRE_StructVectorSetBoxValues(h.rhs, lower, upper, rhs_.data()), "HYPRE_StructVectorSetBoxValues");
  check(HYPRE_StructVectorAssemble(h.rhs), "HYPRE_StructVectorAssemble");
  // The L1 target T as a 2-norm one: |r|_2 <= |r|_1, so |r|_2 <= T is needed
  // and never solves too far; if laden's residual is not met yet, hypre goes
  // on from x with T scaled by the shape |r|_2 / |r|_1 of the residual then.
  const double target_l1 = control.tolerance * norm_factor;
  double target = target_l1;
  for (int round = 0; round < 4 && report.iterations < control.max_iterations; ++round) {
    check(HYPRE_StructVectorSetBoxValues(h.solution, lower, upper, x.data()), "HYPRE_StructVectorSetBoxValues");
    check(HYPRE_StructVectorAssemble(h.solution), "HYPRE_StructVectorAssemble");
    HYPRE_StructPCGSetAbsoluteTol(h.pcg, target);
    HYPRE_StructPCGSetMaxIter(h.pcg, control.max_iterations - report.iterations);
    const HYPRE_Int code = HYPRE_StructPCGSolve(h.pcg, h.matrix, h.rhs, h.solution);
    if (code != 0) {
      if (!HYPRE_CheckError(code, HYPRE_ERROR_CONV)) check(code, "HYPRE_StructPCGSolve");
      HYPRE_ClearAllErrors();  // not converged within the iterations left: judged below
    }
    HYPRE_Int iterations = 0;
    HYPRE_StructPCGGetNumIterations(h.pcg, &iterations);
    report.iterations += iterations;
    check(HYPRE_StructVectorGetBoxValues(h.solution, lower, upper, x.data()), "HYPRE_StructVectorGetBoxValues");
    if (singular_) remove_mean(x);
    residual = measure(shape);
    report.final_residual = residual;
    if (!std::isfinite(residual)) break;
    if (residual <= control.tolerance) {
      report.converged = true;
      break;
    }
    target = std::min(0.5 * target, 0.9 * target_l1 * shape);
  }
  return report;
}

}  // namespace laden::fvm
