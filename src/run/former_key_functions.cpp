#include "former_key_functions.hpp"

namespace laden::dem {
void declare_keys(Schema& schema) { run::declare_solids_keys(schema); }
}  // namespace laden::dem

namespace laden::coupling {
void declare_coupling_keys(Schema& schema) { run::declare_coupling_keys(schema); }
}  // namespace laden::coupling
