#include "ghost_lattice.hpp"

#include <algorithm>
#include <cmath>

namespace laden::sph {

GhostLattice::GhostLattice(const Kernel& kernel, double spacing, int dimension, double delta_ratio)
    : kernel_(kernel),
      dx_(spacing),
      volume_(dimension == 2 ? spacing * spacing : spacing * spacing * spacing),
      support_(kernel_support(kernel)),
      delta2_(delta_ratio * delta_ratio * kernel_smoothing_length(kernel) * kernel_smoothing_length(kernel)),
      dimension_(dimension) {
  const int reach = static_cast<int>(std::ceil(support_ / dx_));
  const int kmax = dimension == 3 ? reach : 0;
  for (int k = -kmax; k <= kmax; ++k)
    for (int i = -reach; i <= reach; ++i) {
      const double s2 = dx_ * dx_ * (double(i) * i + double(k) * k);
      if (s2 < support_ * support_) offsets_.push_back({i * dx_, k * dx_, s2});
    }
  std::stable_sort(offsets_.begin(), offsets_.end(),
                   [](const TangentialOffset& a, const TangentialOffset& b) { return a.squared < b.squared; });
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

namespace {

template <class K>
void sum_ghosts(const K& kernel, const GhostLattice& lattice, double d_a, const Vec3& n, const Vec3& t1,
                const Vec3& t2, const TangentPlane* earlier, int earlier_count, double d_floor, double p2,
                double rho_g_n, double grad_t1, double grad_t2, double shift_1, double shift_2, double sums[6]) {
  const bool shifted = shift_1 != 0.0 || shift_2 != 0.0;
  const double dx = lattice.spacing();
  const double R2 = lattice.support() * lattice.support();
  const double delta2 = lattice.delta2();
  const auto& offsets = lattice.offsets();
  for (int m = 0;; ++m) {
    const double d_k = (m + 0.5) * dx;
    const double normal = d_a + d_k;  // n . (r_a - r_k)
    const double normal2 = normal * normal;
    if (normal2 >= R2) break;
    const double factor = 1.0 + d_k / d_floor;
    for (const auto& offset_on_wall : offsets) {
      TangentialOffset o = offset_on_wall;
      if (shifted) {
        o.i += shift_1;
        o.k += shift_2;
        o.squared = o.i * o.i + o.k * o.k;
      }
      const double r2 = o.squared + normal2;
      if (r2 >= R2) {
        if (shifted) continue;
        break;  // the offsets are sorted by distance
      }
      if (earlier_count > 0) {
        const Vec3 offset = o.i * t1 - normal * n + o.k * t2;  // r_k - r_a
        bool owned_elsewhere = false;
        for (int e = 0; e < earlier_count; ++e)
          if (earlier[e].distance + dot(earlier[e].normal, offset) < 0.0) owned_elsewhere = true;
        if (owned_elsewhere) continue;
      }
      // One division for 1/r and r^2/(r^2 + delta^2); r >= dx/2 > 0.
      const double r = std::sqrt(r2);
      const double denominator = r2 + delta2;
      const double inverse = 1.0 / (r * denominator);
      const double F = kernel.gradient_over_r(r, denominator * inverse);
      // grad_a W_ak = F (r_a - r_k) = F (-i t1 + normal n - k t2)
      // p_a + p_k with p_k of the header
      const double p_sum = p2 - rho_g_n * normal + grad_t1 * o.i + grad_t2 * o.k;
      sums[0] += F * normal * factor;              // continuity
      sums[1] -= p_sum * F * o.i;                  // pressure, t1
      sums[2] += p_sum * F * normal;               // pressure, n
      sums[3] -= p_sum * F * o.k;                  // pressure, t2
      const double viscous = F * (r2 * r * inverse);
      sums[4] += viscous * factor;
      sums[5] += viscous;
    }
  }
}

}  // namespace

void add_wall_ghosts(const GhostLattice& lattice, const GhostParticleState& a, const TangentPlane& plane,
                     const WallSurface& wall, const TangentPlane* earlier, int earlier_count,
                     const TangentPlane* others, int other_count, const GhostPhysics& physics, GhostRates& rates) {
  const double d_a = plane.distance;
  if (d_a < 0.0 || d_a + 0.5 * lattice.spacing() >= lattice.support()) return;
  const Vec3& n = plane.normal;
  Vec3 t1, t2;
  tangent_frame(n, lattice.dimension(), t1, t2);
  const double d_floor = std::max(d_a, physics.min_distance);
  const double rho_g_n = a.density * dot(physics.gravity, n);
  const double grad_t1 = dot(a.pressure_gradient, t1), grad_t2 = dot(a.pressure_gradient, t2);
  // Along the normal of another wall at right angles (a corner), anchor the
  // lattice at that wall too, so its points stay half a spacing off both walls.
  double shift_1 = 0.0, shift_2 = 0.0;
  const double dx = lattice.spacing();
  for (int e = 0; e < other_count; ++e) {
    const double s1 = dot(others[e].normal, t1), s2 = dot(others[e].normal, t2);
    const auto shift = [&](double s) {
      double o = s * (0.5 * dx - others[e].distance);
      return o - dx * std::round(o / dx);
    };
    if (std::abs(std::abs(s1) - 1.0) < 1e-9) shift_1 = shift(s1);
    if (std::abs(std::abs(s2) - 1.0) < 1e-9) shift_2 = shift(s2);
  }
  // Sums in the wall frame: continuity, pressure (t1, n, t2), viscous with and without the factor.
  double sums[6] = {0, 0, 0, 0, 0, 0};
  std::visit(
      [&](const auto& k) {
        sum_ghosts(k, lattice, d_a, n, t1, t2, earlier, earlier_count, d_floor, 2.0 * a.pressure, rho_g_n, grad_t1,
                   grad_t2, shift_1, shift_2, sums);
      },
      lattice.kernel());

  const double ghost_mass = a.density * lattice.ghost_volume();
  const Vec3 relative = a.velocity - wall.velocity;
  const double u_n = dot(relative, n);
  const Vec3 u_t = relative - u_n * n;
  // eq:continuity-SPH with the ghost velocities of eq:bound-vel-cont.
  rates.density_rate += ghost_mass * u_n * sums[0];
  // Pressure term of eq:momentum-SPH with rho_k = rho_a.
  const Vec3 pressure_sum = sums[1] * t1 + sums[2] * n + sums[3] * t2;
  rates.acceleration -= (ghost_mass / (a.density * a.density)) * pressure_sum;
  // Viscous term of eq:momentum-SPH with the ghost velocities of eq:bound-vel-visco.
  Vec3 viscous_velocity = sums[5] * u_n * n;
  if (wall.condition == SlipCondition::no_slip) viscous_velocity += sums[4] * u_t;
  rates.acceleration += (2.0 * physics.kinematic_viscosity * ghost_mass / a.density) * viscous_velocity;
}

}  // namespace laden::sph
