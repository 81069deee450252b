#include "sph_checkpoint.hpp"

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::run {

void save_fluid_state(io::CheckpointWriter& out, const sph::WcsphSolver& solver) {
  const auto& p = solver.particles();
  out.tag("sph-fluid");
  out.value<std::uint64_t>(p.owned());
  out.array(p.position);
  out.array(p.velocity);
  out.array(p.density);
  out.array(p.mass);
  out.array(p.fluid_fraction);
  out.array(p.external_force);
  out.array(p.id);
  out.array(p.acceleration);
  out.array(p.density_rate);
  out.array(solver.neighbours().reference_positions());
}

void load_fluid_state(io::CheckpointReader& in, sph::WcsphSolver& solver) {
  in.tag("sph-fluid");
  const auto owned = in.value<std::uint64_t>();
  if (owned != solver.particles().owned())
    throw InputError(fmt::format("checkpoint holds {} fluid particles, the case sets up {}", owned,
                                 solver.particles().owned()));
  sph::FluidParticles p;
  p.position = in.array<Vec3>();
  p.velocity = in.array<Vec3>();
  p.density = in.array<double>();
  p.mass = in.array<double>();
  p.fluid_fraction = in.array<double>();
  p.external_force = in.array<Vec3>();
  p.id = in.array<std::uint64_t>();
  p.acceleration = in.array<Vec3>();
  p.density_rate = in.array<double>();
  p.pressure.assign(p.position.size(), 0.0);
  p.owned_count = owned;
  const auto reference = in.array<Vec3>();
  solver.restore(std::move(p), reference);
}

}  // namespace laden::run
