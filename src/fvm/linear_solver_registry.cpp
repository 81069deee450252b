// Run-time selection of the linear solvers by name (fvm.pressure_solver,
// fvm.momentum_solver).
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "conjugate_gradient.hpp"
#include "eigen_cg_solver.hpp"
#include "errors.hpp"
#include "hypre_struct_solver.hpp"
#include "linear_solver.hpp"
#include "multigrid_preconditioner.hpp"

namespace laden::fvm {

std::vector<std::string> linear_solver_names() {
  return {"multigrid_cg", "jacobi_cg", "eigen_cg_diagonal", "eigen_cg_ichol", "hypre_pfmg_cg"};
}

std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name) {
  if (name == "multigrid_cg")
    return std::make_unique<ConjugateGradientSolver>(name, std::make_unique<MultigridPreconditioner>());
  if (name == "jacobi_cg")
    return std::make_unique<ConjugateGradientSolver>(name, std::make_unique<JacobiPreconditioner>());
  if (name == "eigen_cg_diagonal") return std::make_unique<EigenConjugateGradientSolver>(false);
  if (name == "eigen_cg_ichol") return std::make_unique<EigenConjugateGradientSolver>(true);
  // The whole grid on this rank (StructBlock's default). SMG (the class's
  // StructPreconditioner::smg) is not offered: 5-13 times slower per solve
  // than PFMG on the pressure systems (bench/fvm_pressure_solvers.sh), and it
  // fails on a periodic axis of odd extent.
  if (name == "hypre_pfmg_cg") return std::make_unique<HypreStructSolver>(name, StructPreconditioner::pfmg);
  throw InputError(fmt::format("unknown linear solver \"{}\"; expected one of: {}", name,
                               fmt::join(linear_solver_names(), ", ")));
}

}  // namespace laden::fvm
