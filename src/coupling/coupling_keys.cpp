#include "coupling_keys.hpp"

#include "simd_choice.hpp"

namespace laden::coupling {

void declare_coupling_keys(Schema& s) {
  s.string("coupling.mode", "two-way",
           "two-way: the fluid feels eps and the reaction of F_int; one-way: the fluid sees eps = 1 and no source")
      .one_of({"one-way", "two-way"});
  s.string("coupling.wall_correction", "nearest",
           "Gamma_a of eq:fluid-fraction-boundary: nearest wall (the paper), product over walls in reach, or none")
      .one_of({"nearest", "product", "none"});
  s.real("coupling.min_fluid_fraction", 0.2, "floor of the fluid fraction eps_a at a fluid particle").range(1e-3, 1.0);
  s.real("coupling.release_time", 0.0,
         "solids are held in place until this time, s (the fluid settles around them); the DEM clock and the "
         "gravity ramp solids.t_damp start at release")
      .non_negative();
  s.real("coupling.fluid_gravity_time", 0.0,
         "fluid.gravity acts on the fluid from this time on, s (an initialisation without body force before)")
      .non_negative();
  s.string("coupling.kernel", "",
           "kernel of the fluid-solid terms W_ai (eq:fluid-fraction, the sampling at solids, eq:f_int_S-F): "
           "cubic_spline (eq:KernelSpline, the paper), quintic_spline, wendland_c2; empty: sph.kernel")
      .one_of({"", "cubic_spline", "quintic_spline", "wendland_c2"});
  s.real("coupling.pair_skin", 0.2, "skin of the fluid-solid pair list, in units of sph.smoothing_length")
      .positive();
  s.boolean("coupling.fraction_matched_fill", true,
            "inside each [[solids.blocks]] region the fluid lattice spacing is dx / eps^(1/3), so the superficial "
            "density starts at eps rho_f (the paper's porous-block initialisation)");
}

CouplingSettings coupling_settings_from_config(const Config& config, double smoothing_length) {
  CouplingSettings c;
  c.mode = config.string("coupling.mode") == "one-way" ? CouplingMode::one_way : CouplingMode::two_way;
  const auto& correction = config.string("coupling.wall_correction");
  c.wall_correction = correction == "product" ? WallCorrection::product
                      : correction == "none"  ? WallCorrection::none
                                              : WallCorrection::nearest;
  c.min_fluid_fraction = config.real("coupling.min_fluid_fraction");
  c.release_time = config.real("coupling.release_time");
  c.fluid_gravity_time = config.real("coupling.fluid_gravity_time");
  c.pair_skin = config.real("coupling.pair_skin") * smoothing_length;
  c.fraction_matched_fill = config.boolean("coupling.fraction_matched_fill");
  c.kernel = config.string("coupling.kernel");
  c.lanes = lane_widths_from_config(config).sph;
  return c;
}

std::string to_string(CouplingMode mode) { return mode == CouplingMode::one_way ? "one-way" : "two-way"; }

}  // namespace laden::coupling
