#include "monitor_solids_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace laden::run {

namespace {

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

// Volume of the part of a sphere of radius r, centred at c, below the level q.
double volume_below(double q, double c, double r) {
  const double h = std::clamp(q - (c - r), 0.0, 2.0 * r);
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

Vec3 component_min(const Vec3& a, const Vec3& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3 component_max(const Vec3& a, const Vec3& b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

}  // namespace

double volume_fraction_level(const std::vector<double>& centres, const std::vector<double>& radii, double fraction) {
  if (centres.empty()) return not_a_number;
  double low = infinity, high = -infinity, total = 0.0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    low = std::min(low, centres[i] - radii[i]);
    high = std::max(high, centres[i] + radii[i]);
    total += volume_below(infinity, centres[i], radii[i]);
  }
  if (fraction >= 1.0) return high;  // the top: near it the volume is flat in q, bisection would stop short
  const double target = fraction * total;
  // The volume below q grows monotonically with q: bisection to round-off.
  for (int iteration = 0; iteration < 200 && high - low > 0.0; ++iteration) {
    const double mid = 0.5 * (low + high);
    if (mid <= low || mid >= high) break;
    double below = 0.0;
    for (std::size_t i = 0; i < centres.size(); ++i) below += volume_below(mid, centres[i], radii[i]);
    (below < target ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

double bed_surface_level(const std::vector<double>& centres, const std::vector<double>& radii) {
  if (centres.empty()) return not_a_number;
  double high = -infinity, total = 0.0, radius_sum = 0.0;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    high = std::max(high, centres[i] + radii[i]);
    total += volume_below(infinity, centres[i], radii[i]);
    radius_sum += radii[i];
  }
  const double a = radius_sum / double(centres.size());  // the slab's half thickness: the mean radius
  const double q25 = volume_fraction_level(centres, radii, 0.25), q75 = volume_fraction_level(centres, radii, 0.75);
  // Solid volume in the slab [q - a, q + a] against half the bulk's, 0.5 (0.5 V / (q75 - q25)) 2a.
  const double half_bulk = 0.5 * total / (q75 - q25) * a;
  const auto excess = [&](double q) {
    double slab = 0.0;
    for (std::size_t i = 0; i < centres.size(); ++i)
      slab += volume_below(q + a, centres[i], radii[i]) - volume_below(q - a, centres[i], radii[i]);
    return slab - half_bulk;
  };
  // Down from the top in steps of a quarter radius to the first level at or above half the bulk,
  // then bisection inside that step (q_hi below half, q_lo at or above).
  const double step = 0.25 * a;
  double q_hi = high, q_lo = high;
  while (excess(q_lo) < 0.0) {
    q_hi = q_lo;
    q_lo -= step;
    if (q_lo < q25) return not_a_number;  // never reached above the bulk's lower quarter: no bed
  }
  if (q_lo == high) return high;
  for (int iteration = 0; iteration < 200 && q_hi - q_lo > 0.0; ++iteration) {
    const double mid = 0.5 * (q_lo + q_hi);
    if (mid <= q_lo || mid >= q_hi) break;
    (excess(mid) < 0.0 ? q_hi : q_lo) = mid;
  }
  return 0.5 * (q_lo + q_hi);
}

SolidsStatistics solids_statistics(const dem::ParticleStore& store, const SphereSelection& selection,
                                   BedDirection direction, std::optional<double> fraction, bool with_surface) {
  SolidsStatistics s;
  s.min_position = s.min_velocity = {infinity, infinity, infinity};
  s.max_position = s.max_velocity = {-infinity, -infinity, -infinity};
  double mass = 0.0, top = -infinity;
  std::vector<double> centres, radii;
  for (std::size_t i = 0; i < store.owned(); ++i) {
    if (!selection.contains(store, i)) continue;
    const Vec3& x = store.position[i];
    const Vec3& v = store.velocity[i];
    const double m = store.mass[i];
    ++s.count;
    mass += m;
    s.mean_position += m * x;
    s.mean_velocity += m * v;
    s.min_position = component_min(s.min_position, x);
    s.max_position = component_max(s.max_position, x);
    s.min_velocity = component_min(s.min_velocity, v);
    s.max_velocity = component_max(s.max_velocity, v);
    s.translational_energy += 0.5 * m * norm2(v);
    s.rotational_energy += 0.5 * store.moment_of_inertia[i] * norm2(store.angular_velocity[i]);
    const double q = direction.sign * x[direction.axis];
    top = std::max(top, q + store.radius[i]);
    if (fraction || with_surface) {
      centres.push_back(q);
      radii.push_back(store.radius[i]);
    }
  }
  if (s.count == 0) {
    const Vec3 none{not_a_number, not_a_number, not_a_number};
    s.mean_position = s.min_position = s.max_position = none;
    s.mean_velocity = s.min_velocity = s.max_velocity = none;
    s.top = s.level = s.surface = not_a_number;
    return s;
  }
  s.mean_position /= mass;
  s.mean_velocity /= mass;
  s.top = direction.sign * top;
  s.level = fraction ? direction.sign * volume_fraction_level(centres, radii, *fraction) : not_a_number;
  s.surface = with_surface ? direction.sign * bed_surface_level(centres, radii) : not_a_number;
  return s;
}

double solids_kinetic_energy(const dem::ParticleStore& store) {
  double e = 0.0;
  for (std::size_t i = 0; i < store.owned(); ++i)
    e += store.mass[i] * norm2(store.velocity[i]) + store.moment_of_inertia[i] * norm2(store.angular_velocity[i]);
  return 0.5 * e;
}

}  // namespace laden::run
