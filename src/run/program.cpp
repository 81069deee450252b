#include "program.hpp"

#include "case_keys.hpp"
#include "dem_simulation.hpp"
#include "domain.hpp"
#include "fvm_dem_simulation.hpp"
#include "fvm_simulation.hpp"
#include "simd_choice.hpp"
#include "sph_dem_simulation.hpp"
#include "sph_simulation.hpp"

namespace laden::run {

Schema full_schema() {
  Schema schema;
  declare_case_keys(schema);
  declare_domain_keys(schema);
  declare_dem_keys(schema);
  declare_sph_keys(schema);
  declare_fvm_keys(schema);
  declare_sph_dem_keys(schema);
  return schema;
}

SimulationRegistry full_registry() {
  SimulationRegistry registry;
  // case.simd (core/simd_choice.hpp) is checked first for every method, also
  // for one whose loops have no lanes (FVM alone): a width this processor
  // does not run is an InputError whatever the case.
  registry.add("none", [](const Config& config, const Domain& domain, io::OutputDir& out) {
    lane_widths_from_config(config);
    return make_dem_simulation(config, domain, out);
  });
  // SPH alone, or SPH coupled to the DEM when the case has solids.
  registry.add("sph", [](const Config& config, const Domain& domain, io::OutputDir& out) {
    lane_widths_from_config(config);
    return case_has_solids(config) ? make_sph_dem_simulation(config, domain, out)
                                        : make_sph_simulation(config, domain, out);
  });
  registry.add("fvm", [](const Config& config, const Domain& domain, io::OutputDir& out) {
    lane_widths_from_config(config);
    return case_has_solids(config) ? make_fvm_dem_simulation(config, domain, out)
                                        : make_fvm_simulation(config, domain, out);
  });
  return registry;
}

}  // namespace laden::run
