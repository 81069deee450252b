// The linear solvers behind the FVM agree with a direct solve on an
// eps-weighted pressure operator (definite with an open face, singular when
// closed), and the multigrid V-cycle is a symmetric preconditioner.
#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <random>

#include "errors.hpp"
#include "linear_solver.hpp"
#include "multigrid_preconditioner.hpp"

namespace laden::fvm {
namespace {

// -div(beta grad) on a box with random beta in [0.3, 1], anisotropic spacing;
// dirichlet: the z-hi face holds 0 half a cell away.
StencilMatrix pressure_operator(std::array<int, 3> n, std::array<bool, 3> periodic, bool dirichlet, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> beta(0.3, 1.0);
  StencilMatrix A;
  A.resize(n, periodic);
  const double h[3] = {1.0, 1.3, 0.7};
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int pos[3] = {i, j, k};
        const std::size_t c = A.id(i, j, k);
        for (int a = 0; a < 3; ++a) {
          const double w = beta(rng) * (h[0] * h[1] * h[2]) / (h[a] * h[a]);
          if (periodic[a] || pos[a] + 1 < n[a]) A.coupling[a][c] = w;
          else if (a == 2 && dirichlet) A.diag[c] += 2.0 * w;
        }
      }
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const std::size_t c = A.id(i, j, k);
        double sum = A.coupling[0][c] + A.coupling[1][c] + A.coupling[2][c];
        sum += i > 0 ? A.coupling[0][A.id(i - 1, j, k)] : (periodic[0] ? A.coupling[0][A.id(n[0] - 1, j, k)] : 0.0);
        sum += j > 0 ? A.coupling[1][A.id(i, j - 1, k)] : (periodic[1] ? A.coupling[1][A.id(i, n[1] - 1, k)] : 0.0);
        sum += k > 0 ? A.coupling[2][A.id(i, j, k - 1)] : (periodic[2] ? A.coupling[2][A.id(i, j, n[2] - 1)] : 0.0);
        A.diag[c] += sum;
      }
  return A;
}

std::vector<double> random_vector(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> d;
  std::vector<double> v(n);
  for (auto& x : v) x = d(rng);
  return v;
}

double relative_residual(const StencilMatrix& A, const std::vector<double>& b, const std::vector<double>& x,
                         bool singular) {
  std::vector<double> Ax(b.size());
  A.apply(x, Ax);
  double mean = 0.0;
  if (singular)
    for (double v : b) mean += v / b.size();
  double r = 0.0, s = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    r += std::pow(b[i] - mean - Ax[i], 2);
    s += std::pow(b[i] - mean, 2);
  }
  return std::sqrt(r / s);
}

TEST(LinearSolvers, AllAgreeWithACholeskySolveOnADefiniteOperator) {
  // Odd sizes and a periodic axis exercise the uneven multigrid coarsening.
  const StencilMatrix A = pressure_operator({13, 10, 9}, {true, false, false}, true, 1);
  ASSERT_FALSE(A.singular());
  const std::vector<double> b = random_vector(A.size(), 2);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(Eigen::SparseMatrix<double>(A.to_sparse()));
  const Eigen::VectorXd reference = direct.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), b.size()));
  for (const auto& name : linear_solver_names()) {
    auto solver = make_linear_solver(name);
    solver->setup(A);
    std::vector<double> x(A.size(), 0.0);
    const SolveReport report = solver->solve(b, x, SolverControl{1e-12, 2000});
    EXPECT_TRUE(report.converged) << name;
    double err = 0.0, ref = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      err = std::max(err, std::abs(x[i] - reference[i]));
      ref = std::max(ref, std::abs(reference[i]));
    }
    std::printf("%-18s %4d iterations, max error %.2e\n", name.c_str(), report.iterations, err / ref);
    EXPECT_LT(err / ref, 1e-7) << name;
  }
}

TEST(LinearSolvers, SingularNeumannOperatorGivesTheZeroMeanSolution) {
  const StencilMatrix A = pressure_operator({16, 12, 10}, {true, false, true}, false, 3);
  ASSERT_TRUE(A.singular());
  const std::vector<double> b = random_vector(A.size(), 4);  // inconsistent: its mean is removed
  for (const auto& name : {std::string("multigrid_cg"), std::string("jacobi_cg")}) {
    auto solver = make_linear_solver(name);
    solver->setup(A);
    std::vector<double> x(A.size(), 1.0);
    const SolveReport report = solver->solve(b, x, SolverControl{1e-11, 3000});
    EXPECT_TRUE(report.converged) << name;
    double mean = 0.0;
    for (double v : x) mean += v / x.size();
    EXPECT_NEAR(mean, 0.0, 1e-10) << name;
    EXPECT_LT(relative_residual(A, b, x, true), 1e-8) << name;
  }
}

TEST(LinearSolvers, MultigridIsFarFasterThanJacobiOnALargeGrid) {
  const StencilMatrix A = pressure_operator({32, 32, 32}, {false, false, false}, true, 5);
  const std::vector<double> b = random_vector(A.size(), 6);
  int iterations[2];
  int index = 0;
  for (const auto& name : {std::string("multigrid_cg"), std::string("jacobi_cg")}) {
    auto solver = make_linear_solver(name);
    solver->setup(A);
    std::vector<double> x(A.size(), 0.0);
    iterations[index++] = solver->solve(b, x, SolverControl{1e-8, 5000}).iterations;
  }
  std::printf("32^3: multigrid_cg %d iterations, jacobi_cg %d\n", iterations[0], iterations[1]);
  EXPECT_LT(iterations[0], 25);
  EXPECT_LT(5 * iterations[0], iterations[1]);
}

TEST(LinearSolvers, MultigridPreconditionerIsSymmetric) {
  const StencilMatrix A = pressure_operator({12, 9, 8}, {false, true, false}, true, 7);
  MultigridPreconditioner M;
  M.setup(A);
  EXPECT_GE(M.levels(), 2);
  const auto a = random_vector(A.size(), 8), b = random_vector(A.size(), 9);
  std::vector<double> Ma(A.size()), Mb(A.size());
  M.apply(a, Ma);
  M.apply(b, Mb);
  double ab = 0.0, ba = 0.0, aa = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ab += Ma[i] * b[i];
    ba += a[i] * Mb[i];
    aa += Ma[i] * a[i];
  }
  EXPECT_NEAR(ab, ba, 1e-10 * std::abs(ab));
  EXPECT_GT(aa, 0.0);
}

TEST(LinearSolvers, UnknownNameListsTheValidOnes) {
  try {
    make_linear_solver("petsc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("multigrid_cg"), std::string::npos);
  }
}

}  // namespace
}  // namespace laden::fvm
