#include <fmt/format.h>
#include <fmt/ranges.h>

#include "drag_di_felice.hpp"
#include "drag_law.hpp"
#include "errors.hpp"

namespace laden::coupling {

std::unique_ptr<DragLaw> DragLawRegistry::make(const std::string& name, const Config& config) const {
  const auto it = factories_.find(name);
  if (it == factories_.end())
    throw InputError(fmt::format("unknown drag law \"{}\"; expected one of: {}", name, fmt::join(names(), ", ")));
  return it->second(config);
}

std::vector<std::string> DragLawRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, factory] : factories_) out.push_back(name);
  return out;
}

DragLawRegistry make_drag_law_registry() {
  DragLawRegistry registry;
  registry.add("di_felice", [](const Config&) { return std::make_unique<DiFeliceDrag>(); });
  registry.add("stokes", [](const Config&) { return std::make_unique<StokesDrag>(); });
  return registry;
}

}  // namespace laden::coupling
