#include "sph_packing.hpp"

#include <cmath>
#include <cstdint>

namespace laden::run {

namespace {

// splitmix64 (Steele, Lea & Flood 2014): a deterministic offset per particle
// and axis, independent of the thread count and the platform.
double unit_offset(std::uint64_t index, int axis) {
  std::uint64_t z = index * 3 + static_cast<std::uint64_t>(axis) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return 2.0 * (static_cast<double>(z >> 11) * 0x1.0p-53) - 1.0;  // in [-1, 1)
}

}  // namespace

void add_packing_lid(std::vector<sph::WallSurface>& walls, const Vec3& up, double top) {
  for (const auto& w : walls)
    if (w.shape == sph::WallSurface::Shape::plane && dot(w.normal, up) < -0.999 &&
        std::abs(dot(w.point, up) - top) < 1e-9 * (1.0 + std::abs(top)))
      return;
  sph::WallSurface lid;
  lid.name = "packing_lid";
  lid.shape = sph::WallSurface::Shape::plane;
  lid.condition = sph::SlipCondition::free_slip;
  lid.point = top * up;
  lid.normal = -1.0 * up;
  walls.push_back(lid);
}

std::vector<Vec3> pack_lattice(const PackingInput& input, const Domain& domain, const PackingSettings& settings) {
  std::vector<Vec3> positions;
  positions.reserve(input.points.size());
  for (const auto& pt : input.points) positions.push_back(pt.position);
  if (settings.steps <= 0 || positions.empty()) return positions;

  sph::WcsphParameters p = input.parameters;
  const double c = p.rates.eos.sound_speed, rho0 = input.reference_density;
  p.rates.gravity = Vec3{};
  p.rates.eos.background_pressure = settings.pressure * rho0 * c * c;
  sph::FluidParticles fluid;
  for (std::size_t a = 0; a < positions.size(); ++a) {
    Vec3 x = positions[a];
    for (int axis = 0; axis < domain.dimension; ++axis)
      x[axis] += settings.jitter * input.spacing * unit_offset(a, axis);
    const double rho = sph::lattice_density(rho0, input.spacing, input.points[a], domain.dimension);
    fluid.add(domain.wrap(x), Vec3{}, rho, rho * input.points[a].cell_volume);
  }
  sph::WcsphSolver solver(p, *input.kernel, domain, input.walls, std::move(fluid));
  solver.initialize();
  for (std::int64_t step = 0; step < settings.steps; ++step) {
    const double dt = solver.stable_time_step();
    solver.advance(dt);
    solver.scale_velocities(1.0 / (1.0 + settings.damping_rate * dt));
  }
  const auto& q = solver.particles();
  for (std::size_t a = 0; a < q.owned(); ++a) positions[q.id[a]] = q.position[a];
  return positions;
}

}  // namespace laden::run
