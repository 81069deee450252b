#include "sph_analysis.hpp"

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::run {

const std::vector<std::string>& sph_analysis_names() {
  static const std::vector<std::string> names{"none", "poiseuille", "cylinder_lattice", "hydrostatic"};
  return names;
}

std::unique_ptr<SphAnalysis> make_sph_analysis(const Config& config, const SphAnalysisContext& context) {
  const std::string& kind = config.string("sph.analysis.kind");
  if (kind == "none") return nullptr;
  if (kind == "poiseuille") return make_poiseuille_analysis(config, context);
  if (kind == "cylinder_lattice") return make_cylinder_lattice_analysis(config, context);
  if (kind == "hydrostatic") return make_hydrostatic_analysis(config, context);
  throw InputError(fmt::format("sph.analysis.kind = \"{}\": unknown analysis", kind));
}

}  // namespace laden::run
