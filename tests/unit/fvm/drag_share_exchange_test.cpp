// The FVM's momentum exchange with the solids at the staggered faces
// (fvm_solver.hpp, FvmSettings::drag_share_source; docs/fvm_coupling.md,
// step 5), worked by hand on a column in a steady state.
//
// A column along z, periodic in x and y, an inlet of superficial velocity U at
// the bottom and an outlet at the top, eps uniform (0.5): continuity makes the
// face velocity u_f = U / eps on every z face, so convection (rho eps u u with
// u uniform) and the viscous terms (du/dz = 0) vanish and the z momentum of an
// interior face between cells L and R is, in a steady state,
//   0 = eps_f (rho g - (p_R - p_L) / h) + (the face's share of the source).
// The cells hold a source S (N/m^3, on the fluid) and a coefficient K:
//   - fvm.momentum_exchange = "drag_share": S is the drag share the solids
//     felt (-sum s_i F_D,i / V_c) and K its derivative K' = dg/du; the face
//     takes eps_f [S_f - K'_f (u - u^n)], S_f = (S_L + S_R) / 2, so
//     (p_R - p_L) / h = rho g + (S_L + S_R) / 2   (eps_f and K' drop out);
//   - the cell average (the paper's): the face takes S_f - K_f u_f, so
//     (p_R - p_L) / h = rho g + [(S_L + S_R) / 2 - (K_L + K_R) / 2 U / eps] / eps.
// A sharing done wrong moves the gradient by 15% or more here: eps_f left out
// of the drag share (rho g + S_f / eps), or K' acting as a drag
// (rho g + S_f - K'_f U / eps), or the cell average's formula.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "fvm_solver.hpp"

namespace laden::fvm {
namespace {

constexpr int layers = 4;
constexpr double h = 0.01;      // cell size, m (2 x 2 x 4 cells)
constexpr double U = 0.01;      // superficial inflow, m/s
constexpr double eps = 0.5;     // fluid fraction, every cell
constexpr double rho = 1000.0;  // kg/m^3
constexpr double g = -9.81;     // m/s^2 along z
const std::array<double, layers> source = {-2000.0, -4000.0, -1000.0, -3000.0};  // S_z per layer, N/m^3
const std::array<double, layers> coefficient = {5.0e4, 1.0e5, 2.0e4, 8.0e4};   // K per layer, kg/(m^3 s)

// The column run to a steady state with the exchange chosen; p at the cell
// centres (x = y = 0 column of cells) per layer.
std::array<double, layers> steady_pressure(bool drag_share) {
  std::array<BoundaryFace, 6> faces;
  for (int f = 0; f < 4; ++f) faces[f].kind = FaceKind::periodic;
  faces[4].kind = FaceKind::inlet;
  faces[4].inflow = {InflowPoint{0.0, Vec3{0.0, 0.0, U}}};
  faces[5].kind = FaceKind::outlet;
  faces[5].pressure = 0.0;
  FvmSettings settings;
  settings.density = rho;
  settings.viscosity = 1.0e-3;
  settings.gravity = Vec3{0.0, 0.0, g};
  settings.pressure.tolerance = 1.0e-13;
  settings.momentum.tolerance = 1.0e-13;
  settings.drag_share_source = drag_share;
  FvmSolver solver(Grid(Vec3{}, Vec3{2 * h, 2 * h, layers * h}, {2, 2, layers}, faces), settings);
  const std::size_t cells = 2 * 2 * layers;
  solver.initialise_fluid_fraction(std::vector<double>(cells, eps));
  solver.set_velocity([](const Vec3&) { return Vec3{0.0, 0.0, U / eps}; });
  std::vector<Vec3> S(cells);
  std::vector<double> K(cells);
  for (std::size_t c = 0; c < cells; ++c) {  // compact order: x fastest, z slowest
    S[c] = Vec3{0.0, 0.0, source[c / 4]};
    K[c] = coefficient[c / 4];
  }
  for (int step = 0; step < 40; ++step) {
    solver.set_momentum_source(S, K);
    solver.advance(0.01);
  }
  std::array<double, layers> p{};
  for (int k = 0; k < layers; ++k) p[k] = solver.pressure(0, 0, k);
  return p;
}

TEST(FvmDragShareExchange, FacePressureGradientIsTheDragShare) {
  const auto p = steady_pressure(true);
  for (int k = 1; k < layers; ++k) {
    const double expected = rho * g + 0.5 * (source[k - 1] + source[k]);
    EXPECT_NEAR((p[k] - p[k - 1]) / h, expected, 1e-6 * std::abs(expected)) << "face above layer " << k - 1;
  }
}

TEST(FvmDragShareExchange, CellAverageTakesTheSourceLessTheDragOverEps) {
  const auto p = steady_pressure(false);
  for (int k = 1; k < layers; ++k) {
    const double S_f = 0.5 * (source[k - 1] + source[k]), K_f = 0.5 * (coefficient[k - 1] + coefficient[k]);
    const double expected = rho * g + (S_f - K_f * U / eps) / eps;
    EXPECT_NEAR((p[k] - p[k - 1]) / h, expected, 1e-6 * std::abs(expected)) << "face above layer " << k - 1;
  }
}

}  // namespace
}  // namespace laden::fvm
