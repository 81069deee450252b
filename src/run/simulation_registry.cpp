#include <fmt/format.h>

#include "errors.hpp"
#include "simulation.hpp"

namespace laden::run {

std::unique_ptr<Simulation> SimulationRegistry::make(const std::string& method, const Config& config,
                                                     const Domain& domain, io::OutputDir& out) const {
  auto it = factories_.find(method);
  if (it == factories_.end()) {
    std::string valid;
    for (const auto& name : names()) valid += (valid.empty() ? "\"" : ", \"") + name + "\"";
    throw InputError(fmt::format("{}: key 'fluid.method' = \"{}\": expected one of {} (this build)",
                                 config.where("fluid.method"), method, valid));
  }
  return it->second(config, domain, out);
}

std::vector<std::string> SimulationRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, factory] : factories_) out.push_back(name);
  return out;
}

}  // namespace laden::run
