// The fvm.* keys of a case file (read by run's FVM setup, fvm_setup.cpp).
// The porous zone's drag law is coupling.drag, declared in coupling_keys.cpp.
#include "case_keys.hpp"
#include "convection_scheme.hpp"
#include "linear_solver.hpp"

namespace laden::run {

void declare_fvm_keys(Schema& schema) {
  // Required for fluid.method = "fvm" (checked when the method is built).
  schema.reals("fvm.cells", {}, "cells per axis [nx, ny, nz] of the Cartesian grid (anisotropic cells allowed)")
      .size(3)
      .optional();
  schema.real("fvm.courant", 0.3, "Courant number max sum_a |u_a| dt / h_a of the variable time step").range(1e-3, 2.0);
  schema.real("fvm.max_dt", 0.0, "upper bound of the time step, s; 0: none").non_negative();
  schema.real("fvm.fixed_dt", 0.0, "constant time step, s, instead of the Courant rule; 0: Courant rule")
      .non_negative();
  schema.string("fvm.convection", "van_leer", "bounded convection scheme (TVD limiter) of the momentum equation")
      .one_of(fvm::convection_scheme_names());
  schema.string("fvm.pressure_solver", "multigrid_cg", "linear solver of the pressure equation")
      .one_of(fvm::linear_solver_names());
  schema.real("fvm.pressure_tolerance", 1e-8, "normalised residual (OpenFOAM definition) of the pressure equation")
      .positive();
  schema.integer("fvm.pressure_max_iterations", 1000, "iteration limit of the pressure solver").at_least(1);
  schema.string("fvm.pressure_residual", "increment",
                "what the pressure residual is normalised by: increment (the pressure-increment system, strict) or "
                "full_pressure (as OpenFOAM does for p; for comparison runs)")
      .one_of({"increment", "full_pressure"});
  schema.string("fvm.momentum_solver", "jacobi_cg", "linear solver of the momentum predictor")
      .one_of(fvm::linear_solver_names());
  schema.real("fvm.momentum_tolerance", 1e-10, "normalised residual of the momentum predictor").positive();
  schema.integer("fvm.subcells", 40, "transfer-grid sub-cells per cell and axis for the fluid fraction").range(1, 1024);
  schema.string("fvm.porosity.mapping", "transfer_grid",
                "fluid fraction of the cells with solids: transfer_grid (the paper's sub-cells) or smoothed (each "
                "sphere's volume spread by a hat kernel; the same weights give the drag's eps and the source)")
      .one_of({"transfer_grid", "smoothed"});
  schema.real("fvm.porosity.smoothing_length", 0.0,
              "half-width of the smoothed mapping's hat kernel per axis, m (support twice this); 0: one cell, h_a")
      .non_negative();
  schema.vec3("fvm.grid_hi", Vec3{}, "upper corner of the FVM grid, m, if below the domain's (e.g. an open top at "
                                     "the free surface of a taller container); the faces keep the domain's kinds")
      .optional();
  schema.string("fvm.velocity_sampling", "cell",
                "fluid velocity at a particle: cell (of the cell containing it, as the paper) or trilinear")
      .one_of({"cell", "trilinear"});
  schema.string("fvm.momentum_exchange", "cell_average",
                "how the fluid takes the solids' drag: cell_average (each face the mean of its cells' -F_D sources, "
                "the paper's) or drag_share (the drag share F_D / eps_i the solids felt, times eps_f on the face: "
                "the fluid's pressure drop then carries exactly what the spheres feel; docs/coupling.md)")
      .one_of({"cell_average", "drag_share"});
  schema.vec3("fvm.initial_velocity", Vec3{}, "uniform initial velocity, m/s");
  schema.vec3("fvm.mean_pressure_gradient", Vec3{},
              "mean pressure gradient G of a periodic box, Pa/m, which a periodic pressure cannot carry: the fluid "
              "gets the force -eps G per volume besides eps rho_f g (a settling suspension: G = rho_mix g); only "
              "along periodic axes");
  schema.boolean("fvm.hydrostatic_initial_pressure", true,
                 "start from p = rho g . (x - x_open) along bounded axes (x_open: an open face, else the box corner)");
  schema.real("fvm.divergence_courant", 20.0, "stop (exit code 3) when a step's Courant number exceeds this")
      .positive();
  schema.integer("fvm.max_unconverged_solves", 3,
                 "stop (exit code 3) when one linear solve (a momentum component or the pressure) has ended above "
                 "its tolerance in this many consecutive steps; each one is counted (series.csv, summary.json) "
                 "and logged; 0: only count")
      .at_least(0);

  schema.boolean("fvm.porous_zone.enabled", false,
                 "a fixed porous medium: spheres at rest, uniform fluid fraction, drag from coupling.drag");
  schema.vec3("fvm.porous_zone.lo", Vec3{}, "lower corner of the zone, m (cells whose centre lies inside)")
      .optional();
  schema.vec3("fvm.porous_zone.hi", Vec3{}, "upper corner of the zone, m").optional();
  schema.real("fvm.porous_zone.fluid_fraction", 0.779, "fluid fraction eps of the zone").range(0.05, 1.0);
  schema.real("fvm.porous_zone.sphere_diameter", 0.004, "diameter of the spheres of the zone, m").positive();
}

}  // namespace laden::run
