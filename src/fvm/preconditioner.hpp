// Preconditioners for the conjugate-gradient solver: z = M^{-1} r, M symmetric
// positive definite (on the range of A when A is singular).
#pragma once
#include <memory>
#include <vector>

#include "stencil_matrix.hpp"

namespace laden::fvm {

class Preconditioner {
 public:
  virtual ~Preconditioner() = default;
  virtual void setup(const StencilMatrix& A) = 0;
  virtual void apply(const std::vector<double>& r, std::vector<double>& z) = 0;
};

class JacobiPreconditioner final : public Preconditioner {
 public:
  void setup(const StencilMatrix& A) override;
  void apply(const std::vector<double>& r, std::vector<double>& z) override;

 private:
  std::vector<double> inverse_diag_;
};

}  // namespace laden::fvm
