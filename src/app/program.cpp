#include "program.hpp"

#include "case_keys.hpp"
#include "domain.hpp"
#include "sph_simulation.hpp"

namespace laden::app {

Schema full_schema() {
  Schema schema;
  run::declare_case_keys(schema);
  declare_domain_keys(schema);
  run::declare_sph_keys(schema);
  return schema;
}

run::SimulationRegistry full_registry() {
  run::SimulationRegistry registry;
  registry.add("sph", run::make_sph_simulation);
  return registry;
}

}  // namespace laden::app
