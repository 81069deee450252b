// The sph.* keys of a case file (read by run's SPH setup, sph_setup.cpp);
// sph.analysis.* are with the other analyses in analysis_keys.cpp.
#include "case_keys.hpp"
#include "kernel.hpp"
#include "wall_model.hpp"

namespace laden::run {

void declare_sph_keys(Schema& schema) {
  // Required for fluid.method = "sph" (checked when the method is built, so a
  // case of another method need not give them).
  schema.real("sph.spacing", "initial particle spacing dx, m; also the ghost lattice spacing").positive().optional();
  schema.real("sph.smoothing_length", "smoothing length h, m (the paper: 1.2 dx to 1.5 dx)").positive().optional();
  schema.real("sph.sound_speed", "numerical speed of sound c of eq:state, m/s (about 10 u_max)").positive().optional();

  schema.string("sph.kernel", "cubic_spline", "smoothing kernel").one_of(sph::kernel_names());
  schema.real("sph.background_pressure", 0.0, "background pressure B of eq:state, Pa; 0 for a free surface")
      .non_negative();
  schema.real("sph.eos_gamma", 7.0, "exponent gamma of the Tait equation of state (eq:state)").positive();
  schema.real("sph.viscosity_delta", 0.1, "delta / h in the Morris viscous term of eq:momentum-SPH").positive();

  schema.real("sph.density_diffusion", 0.0,
              "delta of delta-SPH density diffusion (Molteni & Colagrossi 2009, hydrostatic part removed); "
              "0: off, as in the paper; DualSPHysics uses 0.1")
      .non_negative();
  schema.real("sph.artificial_viscosity", 0.0,
              "alpha of Monaghan's artificial viscosity on approaching fluid pairs; 0: off, as in the paper; "
              "DualSPHysics uses 0.01")
      .non_negative();
  schema.real("sph.dt.cfl", 0.25, "CFL coefficient: dt <= C h / (c + max|u|)").positive();
  schema.real("sph.dt.viscous", 0.125, "viscous coefficient: dt <= C h^2 / nu").positive();
  schema.real("sph.dt.force", 0.25, "force coefficient: dt <= C sqrt(h / max|a|)").positive();
  schema.real("sph.dt.max", 0.0, "upper bound of the time step, s; 0: none").non_negative();
  schema.real("sph.neighbour_skin", 0.2, "Verlet skin of the pair list, in units of h").positive();
  schema.string("sph.wall.model", "ghost",
                "wall treatment: ghost (the paper's private ghosts per fluid particle) or adami (fixed wall "
                "particles behind the walls, pressure extrapolated from the fluid; Adami, Hu & Adams 2012)")
      .one_of(sph::wall_model_names());
  schema.boolean("sph.wall.pressure_floor", true,
                 "adami: the wall particles' extrapolated pressure is kept >= 0, so a wall never pulls the fluid "
                 "(free-surface flow); false: eq. 27 of Adami et al. as it stands");
  schema.real("sph.wall.min_distance", 0.25,
              "floor of the wall distance d_a in the ghost velocity factor 1 + d_k/d_a, in units of dx")
      .positive();

  schema.boolean("sph.wall.tangential_pressure_gradient", true,
                 "ghost pressure follows the fluid's pressure gradient along the wall (needed for side walls "
                 "under gravity); false: only the hydrostatic extrapolation along the normal");

  schema.table_array("sph.fill", "boxes filled with fluid particles; none: the whole container");
  schema.vec3("sph.fill[].lo", "lower corner of the box, m");
  schema.vec3("sph.fill[].hi", "upper corner of the box, m");
  schema.real("sph.fill[].spacing", 0.0,
              "local spacing s, m; the superficial density is rho0 (dx/s)^D; 0: sph.spacing")
      .non_negative();
  schema.string("sph.initial_pressure", "uniform",
                "uniform: rho = rho0 everywhere; hydrostatic: rho from rho0 g depth below the highest fill box")
      .one_of({"uniform", "hydrostatic"});
  schema.integer("sph.packing.steps", 0,
                 "steps of particle packing before t = 0: the start lattice, jittered, relaxed by the fluid solver "
                 "under a uniform pressure without gravity (a lid at the free surface), so the fluid starts on a "
                 "stable arrangement (src/run/sph_packing.hpp, docs/sph.md); 0: the lattice as generated")
      .at_least(0);
  schema.real("sph.packing.jitter", 0.05, "packing: amplitude of the deterministic start offset, in units of dx")
      .range(0.0, 0.4);
  schema.real("sph.packing.pressure", 0.3, "packing: uniform background pressure, in units of rho0 c^2").positive();
  schema.real("sph.packing.damping_rate", 200.0, "packing: velocity damping rate, 1/s: u *= 1/(1 + rate dt)")
      .non_negative();
  schema.real("sph.packing.gravity_duration", 0.0,
              "packing, second stage: s of fluid time the packed fill relaxes under the run's own conditions "
              "(gravity, hydrostatic densities, the case's walls, the free surface free) before t = 0, so the run "
              "starts from the equilibrium of its discrete equations (src/run/sph_gravity_relaxation.hpp, "
              "docs/sph.md); only after the first stage (sph.packing.steps > 0); 0: no second stage")
      .non_negative();
  schema.real("sph.packing.gravity_damping_rate", 10.0,
              "packing, second stage: velocity damping rate, 1/s: u *= 1/(1 + rate dt); light, so the slow "
              "re-arrangement is not over-damped")
      .non_negative();
  schema.real("sph.obstacle_clearance", 0.5,
              "no particle is generated closer than this to a cylinder, in units of dx")
      .non_negative();

  schema.table_array("sph.cylinders", "solid cylinders (fluid outside), ghost walls on the tangent plane");
  schema.vec3("sph.cylinders[].center", "a point on the axis, m");
  schema.real("sph.cylinders[].radius", "radius, m").positive();
  schema.vec3("sph.cylinders[].axis", Vec3{0.0, 0.0, 1.0}, "axis direction (2D: z)");
  schema.string("sph.cylinders[].fluid", "no-slip", "fluid condition on the surface").one_of({"no-slip", "free-slip"});
  schema.vec3("sph.cylinders[].velocity", Vec3{}, "surface velocity u_bc, m/s");

  schema.real("sph.settling.duration", 0.0,
              "length of an initial settling phase with damped velocities, s (counted in case time)")
      .non_negative();
  schema.real("sph.settling.damping_rate", 100.0, "velocity damping rate during settling, 1/s: u *= 1/(1 + rate dt)")
      .non_negative();

  schema.real("sph.guard.max_density_deviation", 0.3,
              "stop when |rho_bar/(eps rho0) - 1| exceeds this (exit code 3)")
      .positive();
  schema.real("sph.guard.max_speed_ratio", 1.0, "stop when a speed exceeds this times the sound speed").positive();
  schema.real("sph.guard.warn_speed_ratio", 0.1,
              "warn once when max |u| exceeds this times the sound speed (weakly compressible limit; 0: never)")
      .non_negative();

  schema.vec3("sph.flow_control.superficial_velocity", Vec3{},
              "an SPH bed in a periodic column: target mean superficial velocity <eps u> over the container, m/s; "
              "a body force on the fluid is adjusted every step to reach it (src/sph/flow_controller.hpp); the axes "
              "of its non-zero components must be periodic")
      .optional();
  schema.rows("sph.flow_control.superficial_velocity_table", 4,
              "an SPH bed in a periodic column: rows [t, ux, uy, uz] of the target mean superficial velocity, times "
              "strictly increasing, piecewise linear in time and held beyond the first and last rows, s and m/s "
              "(a velocity ramp; the rows of walls[].inflow_table); instead of sph.flow_control.superficial_velocity")
      .optional();
  schema.real("sph.flow_control.rate", 20.0,
              "rate omega of the flow controller, 1/s (PI law a = I + 2 omega e, dI/dt = omega^2 e)")
      .positive();
}

}  // namespace laden::run
