#include "ghost_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace laden::sph {

GhostLattice::GhostLattice(const Kernel& kernel, double spacing, int dimension, double delta_ratio)
    : dx_(spacing), volume_(dimension == 2 ? spacing * spacing : spacing * spacing * spacing), dimension_(dimension) {
  const double support = kernel_support(kernel);
  const double h = kernel_smoothing_length(kernel);
  const double delta2 = delta_ratio * delta_ratio * h * h;
  const int reach = static_cast<int>(std::ceil(support / dx_));
  const int kmax = dimension == 3 ? reach : 0;
  layer_start_.push_back(0);
  for (int j = -1; j >= -reach; --j) {
    for (int k = -kmax; k <= kmax; ++k)
      for (int i = -reach; i <= reach; ++i) {
        const double r2 = dx_ * dx_ * (double(i) * i + double(j) * j + double(k) * k);
        if (r2 >= support * support) continue;
        const double r = std::sqrt(r2);
        const double F = std::visit([&](const auto& kern) { return kern.gradient_over_r(r); }, kernel);
        offsets_.push_back({double(i) * dx_, double(j) * dx_, double(k) * dx_, F, F * r2 / (r2 + delta2)});
      }
    layer_start_.push_back(offsets_.size());
  }
}

void tangent_frame(const Vec3& n, int dimension, Vec3& t1, Vec3& t2) {
  if (dimension == 2) {
    t1 = Vec3{-n.y, n.x, 0.0};
    t2 = Vec3{};
    return;
  }
  // The axis least aligned with n keeps the frame of an axis-aligned wall on
  // the coordinate axes, so the lattices of two walls at a corner coincide.
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const Vec3 e = (ax <= ay && ax <= az) ? Vec3{1, 0, 0} : (ay <= az ? Vec3{0, 1, 0} : Vec3{0, 0, 1});
  t1 = cross(n, e);
  t1 /= norm(t1);
  t2 = cross(n, t1);
}

void add_wall_ghosts(const GhostLattice& lattice, const GhostParticleState& a, const TangentPlane& plane,
                     const WallSurface& wall, const TangentPlane* earlier, int earlier_count,
                     const GhostPhysics& physics, GhostRates& rates) {
  const double dx = lattice.spacing();
  const double d_a = plane.distance;
  if (d_a < 0.0) return;  // behind the wall: reported by the stability guard
  const auto first_layer = static_cast<std::size_t>(std::floor(d_a / dx));
  const std::size_t begin = lattice.layer_start(first_layer);
  const std::size_t end = lattice.offsets().size();
  if (begin >= end) return;

  const Vec3& n = plane.normal;
  Vec3 t1, t2;
  tangent_frame(n, lattice.dimension(), t1, t2);
  const double d_floor = std::max(d_a, physics.min_distance);
  const double g_n = dot(physics.gravity, n);

  // Sums in the wall frame; see the header for the ghost's state.
  double continuity = 0.0;            // sum F (n . (r_a - r_k)) (1 + d_k/d_a)
  double pressure_t1 = 0.0, pressure_n = 0.0, pressure_t2 = 0.0;  // sum (p_a + p_k) F (r_a - r_k)
  double viscous_factor = 0.0, viscous_plain = 0.0;               // sum K (1 + d_k/d_a), sum K
  for (std::size_t g = begin; g < end; ++g) {
    const GhostOffset& o = lattice.offsets()[g];
    const double d_k = -(d_a + o.j);
    if (d_k <= 0.0) continue;  // on or in front of the wall (first layer only)
    if (earlier_count > 0) {
      const Vec3 offset = o.i * t1 + o.j * n + o.k * t2;
      bool owned_elsewhere = false;
      for (int e = 0; e < earlier_count; ++e)
        if (earlier[e].distance + dot(earlier[e].normal, offset) < 0.0) owned_elsewhere = true;
      if (owned_elsewhere) continue;
    }
    const double factor = 1.0 + d_k / d_floor;
    continuity += o.gradient * (-o.j) * factor;
    const double p_sum = 2.0 * a.pressure + a.density * g_n * o.j;
    pressure_t1 += p_sum * o.gradient * (-o.i);
    pressure_n += p_sum * o.gradient * (-o.j);
    pressure_t2 += p_sum * o.gradient * (-o.k);
    viscous_factor += o.viscous * factor;
    viscous_plain += o.viscous;
  }

  const double ghost_mass = a.density * lattice.ghost_volume();
  const Vec3 relative = a.velocity - wall.velocity;
  const double u_n = dot(relative, n);
  const Vec3 u_t = relative - u_n * n;
  // eq:continuity-SPH with the ghost velocities of eq:bound-vel-cont.
  rates.density_rate += ghost_mass * u_n * continuity;
  // Pressure term of eq:momentum-SPH with rho_k = rho_a.
  const Vec3 pressure_sum = pressure_t1 * t1 + pressure_n * n + pressure_t2 * t2;
  rates.acceleration -= (ghost_mass / (a.density * a.density)) * pressure_sum;
  // Viscous term of eq:momentum-SPH with the ghost velocities of eq:bound-vel-visco.
  Vec3 viscous_velocity = viscous_plain * u_n * n;
  if (wall.condition == SlipCondition::no_slip) viscous_velocity += viscous_factor * u_t;
  rates.acceleration += (2.0 * physics.kinematic_viscosity * ghost_mass / a.density) * viscous_velocity;
}

}  // namespace laden::sph
