#include "program.hpp"

#include "case_keys.hpp"
#include "domain.hpp"

namespace laden::app {

Schema full_schema() {
  Schema schema;
  run::declare_case_keys(schema);
  declare_domain_keys(schema);
  return schema;
}

run::SimulationRegistry full_registry() {
  run::SimulationRegistry registry;
  return registry;
}

}  // namespace laden::app
