#include "sph_gravity_relaxation.hpp"

#include <utility>

namespace laden::run {

sph::FluidParticles relax_under_gravity(const sph::WcsphParameters& parameters, const sph::Kernel& kernel,
                                        const Domain& domain, const std::vector<sph::WallSurface>& walls,
                                        sph::FluidParticles fluid, const GravityRelaxationSettings& settings) {
  if (settings.duration <= 0.0 || fluid.owned() == 0) return fluid;
  sph::WcsphSolver solver(parameters, kernel, domain, walls, std::move(fluid));
  solver.initialize();
  for (double t = 0.0; t < settings.duration;) {
    const double dt = solver.stable_time_step();
    solver.advance(dt);
    solver.scale_velocities(1.0 / (1.0 + settings.damping_rate * dt));
    t += dt;
  }
  const auto& q = solver.particles();
  sph::FluidParticles relaxed;
  std::vector<std::size_t> at(q.owned());
  for (std::size_t a = 0; a < q.owned(); ++a) at[q.id[a]] = a;
  for (const std::size_t a : at) relaxed.add(q.position[a], Vec3{}, q.density[a], q.mass[a]);
  return relaxed;
}

}  // namespace laden::run
