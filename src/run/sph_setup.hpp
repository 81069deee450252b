// Builds the SPH fluid of a case: parameters from the sph.* and fluid.*
// keys, the walls (the Domain's planes plus [[sph.cylinders]]) and the
// initial particles from [[sph.fill]].
#pragma once
#include <memory>

#include "config.hpp"
#include "domain.hpp"
#include "wcsph_solver.hpp"

namespace laden::run {

struct SphCase {
  sph::WcsphParameters parameters;
  sph::Kernel kernel{sph::CubicSpline(1.0, 3)};
  std::vector<sph::WallSurface> walls;
  sph::FluidParticles particles;
  double smoothing_length = 0.0;
  double spacing = 0.0;
  double reference_density = 0.0;
  double dynamic_viscosity = 0.0;
  Vec3 gravity;
};

SphCase sph_case_from_config(const Config& config, const Domain& domain);

}  // namespace laden::run
