// Geometric multigrid V-cycle on the structured 7-point operator, used as the
// preconditioner of CG for the pressure equation. Coarse levels aggregate 2
// cells per axis (the last one alone on an odd axis); the coarse operator is
// half the Galerkin product P^T A P of piecewise-constant P, which is the
// re-discretised operator on a uniform grid and keeps the eps-weighted face
// coefficients of the fine level. Smoother: red-black Gauss-Seidel, run in
// reverse order after the coarse correction so the cycle stays symmetric
// (damped Jacobi on levels where a periodic axis has an odd size). Coarsest
// level: dense Cholesky.
#pragma once
#include <Eigen/Dense>

#include "preconditioner.hpp"

namespace laden::fvm {

class MultigridPreconditioner final : public Preconditioner {
 public:
  explicit MultigridPreconditioner(int smoothing_sweeps = 2, std::size_t coarsest_size = 64)
      : sweeps_(smoothing_sweeps), coarsest_size_(coarsest_size) {}
  void setup(const StencilMatrix& A) override;
  void apply(const std::vector<double>& r, std::vector<double>& z) override;
  int levels() const { return static_cast<int>(levels_.size()); }

 private:
  struct Level {
    StencilMatrix A;            // level 0 holds a copy too, so setup is self-contained
    std::vector<double> x, b, r;
    std::vector<double> inverse_diag;
    std::vector<std::size_t> parent;  // coarse cell of each cell (to the next level)
    bool red_black = true;
  };
  void cycle(std::size_t level);
  void smooth(Level& L, bool forward);
  void residual(Level& L);

  int sweeps_;
  std::size_t coarsest_size_;
  std::vector<Level> levels_;
  Eigen::LLT<Eigen::MatrixXd> coarse_factor_;
  bool coarse_singular_ = false;
};

}  // namespace laden::fvm
