#include "convection_scheme.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "errors.hpp"

namespace laden::fvm {

std::vector<std::string> convection_scheme_names() { return {"van_leer", "minmod", "upwind", "central"}; }

ConvectionScheme convection_scheme_from_name(const std::string& name) {
  if (name == "van_leer") return ConvectionScheme::van_leer;
  if (name == "minmod") return ConvectionScheme::minmod;
  if (name == "upwind") return ConvectionScheme::upwind;
  if (name == "central") return ConvectionScheme::central;
  throw InputError(fmt::format("unknown convection scheme \"{}\"; expected one of: {}", name,
                               fmt::join(convection_scheme_names(), ", ")));
}

}  // namespace laden::fvm
