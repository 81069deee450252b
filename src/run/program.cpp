#include "program.hpp"

#include "case_keys.hpp"
#include "coupled_simulation.hpp"
#include "dem_setup.hpp"
#include "domain.hpp"
#include "fvm_simulation.hpp"
#include "monitor_keys.hpp"
#include "simd_choice.hpp"
#include "sph_simulation.hpp"

namespace laden::run {

Schema full_schema() {
  Schema schema;
  declare_case_keys(schema);
  declare_domain_keys(schema);
  declare_solids_keys(schema);
  declare_sph_keys(schema);
  declare_sph_analysis_keys(schema);
  declare_fvm_keys(schema);
  declare_coupling_keys(schema);
  declare_coupled_analysis_keys(schema);
  declare_monitor_keys(schema);
  declare_parallel_keys(schema);
  return schema;
}

SimulationRegistry full_registry() {
  SimulationRegistry registry;
  // case.simd (core/simd_choice.hpp) is checked first for every method, also
  // for one whose loops have no lanes (FVM alone): a width this processor
  // does not run is an InputError whatever the case.
  registry.add("none", [](const Config& config, const Domain& domain, io::OutputDir& out) {
    lane_widths_from_config(config);
    return make_coupled_simulation(config, domain, out);
  });
  // A fluid alone, or coupled to the DEM when the case has solids: one coupled
  // simulation for every method.
  registry.add("sph", [](const Config& config, const Domain& domain, io::OutputDir& out) {
    lane_widths_from_config(config);
    return dem::case_has_spheres(config) ? make_coupled_simulation(config, domain, out)
                                        : make_sph_simulation(config, domain, out);
  });
  registry.add("fvm", [](const Config& config, const Domain& domain, io::OutputDir& out) {
    lane_widths_from_config(config);
    return dem::case_has_spheres(config) ? make_coupled_simulation(config, domain, out)
                                        : make_fvm_simulation(config, domain, out);
  });
  return registry;
}

}  // namespace laden::run
