// hypre's structured-grid conjugate gradients (HYPRE_StructPCG) preconditioned
// by one V-cycle of its PFMG (Ashby & Falgout 1996, semicoarsening with point
// relaxation) or SMG (Schaffer 1998; Brown, Falgout & Jones 2000,
// semicoarsening with plane smoothing), behind the LinearSolver interface: the
// library the FVM's solves take to many ranks (docs/parallel.md, "Pressure
// solver for the FVM over ranks: measured").
//
// The StencilMatrix becomes a symmetric HYPRE_StructMatrix holding each cell's
// centre and its +x, +y, +z couplings (hypre adds the transposed entries), on
// one box of the grid: the caller's block of a global grid (StructBlock), by
// default the whole grid on this rank alone (MPI_COMM_SELF). A block of a
// decomposed grid gives its lower corner and the global extents (the periodic
// wrap is the global one) and its own cells' couplings, the last layer's being
// those to the neighbour block's first cells; hypre exchanges what lies across.
//
// hypre calls MPI (even on MPI_COMM_SELF): when the program did not initialise
// it (a plain `laden run`, not under mpirun) the first of these solvers does,
// and MPI is finalised at exit.
//
// Tolerance: laden's normalised L1 residual (linear_solver.hpp), not hypre's
// relative 2-norm. The target T = tol * factor on sum|r| is handed to hypre
// as the absolute 2-norm tolerance T (|r|_2 <= |r|_1: needed, never too far);
// after hypre returns, laden's own residual of the true r = b - A x decides,
// and hypre continues from x with T scaled by that r's |r|_2 / |r|_1 if it is
// not yet met.
#pragma once
#include <array>
#include <memory>

#include "linear_solver.hpp"

namespace laden::fvm {

enum class StructPreconditioner { pfmg, smg };

// The box of unknowns the matrix holds, inside the global grid.
struct StructBlock {
  std::array<int, 3> lower{0, 0, 0};         // global index of the matrix's cell (0, 0, 0)
  std::array<int, 3> global_cells{0, 0, 0};  // extents of the global grid; 0: the matrix's own
  bool across_ranks = false;                 // false: this rank alone (MPI_COMM_SELF); true: MPI_COMM_WORLD
};

class HypreStructSolver final : public LinearSolver {
 public:
  HypreStructSolver(std::string name, StructPreconditioner preconditioner, StructBlock block = {});
  ~HypreStructSolver() override;
  HypreStructSolver(const HypreStructSolver&) = delete;
  HypreStructSolver& operator=(const HypreStructSolver&) = delete;

  std::string name() const override { return name_; }
  void setup(const StencilMatrix& A) override;
  SolveReport solve(const std::vector<double>& b, std::vector<double>& x,
                    const SolverControl& control) override;

 private:
  struct Impl;
  std::string name_;
  StructPreconditioner preconditioner_;
  StructBlock block_;
  std::unique_ptr<Impl> impl_;
  const StencilMatrix* A_ = nullptr;
  bool singular_ = false;
  std::vector<double> row_sum_, rhs_, Ax_;
};

}  // namespace laden::fvm
