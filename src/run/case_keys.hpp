// Keys every case has: case.* (name, duration, output intervals) and the
// physics of the fluid, fluid.*, shared by both fluid methods.
#pragma once
#include "schema.hpp"

namespace laden::run {

void declare_case_keys(Schema& schema);

}  // namespace laden::run
