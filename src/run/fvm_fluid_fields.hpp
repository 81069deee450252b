// The monitors' view of an FVM fluid (fluid_fields.hpp):
//   at(x)          velocity trilinear in each component's staggered lattice
//                  (FvmSolver::velocity_at), pressure and eps trilinear between
//                  cell centres (constant beyond the outer centres of a
//                  non-periodic axis, wrapped on a periodic one); no density;
//   plane_mean     without a thickness, the plane x_axis = level, linear between
//                  the layers of cell centres; with one, the slab, each cell
//                  weighted by its overlap (fvm_dem_slab.hpp);
//   box_mean       cells weighted by their overlap volume with the box;
//   extent         none: the grid is full of fluid (std::logic_error);
//   kinetic energy FvmSolver::kinetic_energy, sum 1/2 rho eps |u|^2 V.
#pragma once
#include "fluid_fields.hpp"
#include "fvm_solver.hpp"

namespace laden::run {

class FvmFluidFields final : public FluidFields {
 public:
  explicit FvmFluidFields(const fvm::FvmSolver& fluid) : fluid_(fluid) {}

  std::string method() const override { return "fvm"; }
  bool has_density() const override { return false; }
  FluidPointValues at(const Vec3& x) const override;
  FluidPlaneValues plane_mean(int axis, double level, std::optional<double> thickness) const override;
  FluidBoxValues box_mean(const Vec3& lo, const Vec3& hi) const override;
  double extent(int axis, bool max_side) const override;
  double kinetic_energy() const override { return fluid_.kinetic_energy(); }
  // The cell sizes.
  Vec3 gradient_steps() const override;

 private:
  const fvm::FvmSolver& fluid_;
};

}  // namespace laden::run
