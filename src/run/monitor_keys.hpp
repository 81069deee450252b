// The [[monitors]] keys of a case file: measurements written to
// monitors/<name>.csv and summarised in summary.json (monitor_set.hpp).
#pragma once
#include "schema.hpp"

namespace laden::run {

void declare_monitor_keys(Schema& schema);

}  // namespace laden::run
