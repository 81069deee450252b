#include "wall_particles.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::sph {

namespace {

struct AxisLattice {
  double lo = 0.0, side = 0.0;
  int first = 0, last = 0;  // indices i of the points lo + (i + 1/2) side, inclusive
};

AxisLattice axis_lattice(const Domain& domain, int axis, double spacing, double support) {
  AxisLattice l;
  const double L = domain.hi[axis] - domain.lo[axis];
  const int count = std::max(1, static_cast<int>(std::lround(L / spacing)));
  l.lo = domain.lo[axis];
  l.side = L / count;
  l.first = 0;
  l.last = count - 1;
  if (!domain.periodic[axis]) {
    const int layers = static_cast<int>(std::ceil(support / l.side));
    l.first = -layers;
    l.last = count - 1 + layers;
  }
  return l;
}

}  // namespace

WallParticles build_wall_particles(const Domain& domain, const std::vector<WallSurface>& walls, double spacing,
                                   double support, double plane_z) {
  if (!(spacing > 0.0) || !(support > 0.0)) throw std::invalid_argument("build_wall_particles: bad spacing");
  const int dim = domain.dimension;
  WallParticles out;
  AxisLattice axes[3];
  out.volume = 1.0;
  for (int a = 0; a < dim; ++a) {
    axes[a] = axis_lattice(domain, a, spacing, support);
    out.volume *= axes[a].side;
  }
  std::vector<std::uint32_t> planes, cylinders;
  for (std::uint32_t w = 0; w < walls.size(); ++w)
    (walls[w].shape == WallSurface::Shape::plane ? planes : cylinders).push_back(w);
  const double support2 = support * support;

  // Planes: the container's lattice behind them.
  if (!planes.empty()) {
    const int k_first = dim == 3 ? axes[2].first : 0, k_last = dim == 3 ? axes[2].last : 0;
    for (int k = k_first; k <= k_last; ++k)
      for (int j = axes[1].first; j <= axes[1].last; ++j)
        for (int i = axes[0].first; i <= axes[0].last; ++i) {
          const Vec3 x{axes[0].lo + (i + 0.5) * axes[0].side, axes[1].lo + (j + 0.5) * axes[1].side,
                       dim == 3 ? axes[2].lo + (k + 0.5) * axes[2].side : plane_z};
          double depth2 = 0.0, deepest = 0.0;
          Vec3 towards_fluid;
          std::uint32_t owner = 0;
          for (const std::uint32_t w : planes) {
            const double d = dot(x - walls[w].point, walls[w].normal);
            if (d >= 0.0) continue;
            depth2 += d * d;
            towards_fluid += (-d) * walls[w].normal;
            if (-d > deepest) deepest = -d, owner = w;
          }
          if (depth2 == 0.0 || depth2 >= support2) continue;
          out.position.push_back(x);
          out.normal.push_back(towards_fluid / norm(towards_fluid));
          out.wall.push_back(owner);
        }
  }

  // Cylinders: rings inside the surface.
  for (const std::uint32_t w : cylinders) {
    const WallSurface& c = walls[w];
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(std::abs(c.axis[a]) - 1.0) < 1e-12) axis = a;
    if (axis < 0 || (dim == 2 && axis != 2))
      throw InputError(fmt::format("sph.cylinders[].axis = [{}, {}, {}] ({}): with sph.wall.model = \"adami\" expected "
                                   "a coordinate axis ([0, 0, 1] in 2D)",
                                   c.axis.x, c.axis.y, c.axis.z, c.name));
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    std::vector<double> along;
    if (dim == 2) {
      along.push_back(plane_z);
    } else {
      const AxisLattice& l = axes[axis];
      for (int i = l.first; i <= l.last; ++i) along.push_back(l.lo + (i + 0.5) * l.side);
    }
    for (int m = 0;; ++m) {
      const double depth = (m + 0.5) * spacing;
      const double r = c.radius - depth;
      if (depth >= support || r < 0.25 * spacing) break;
      const int count = std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi * r / spacing)));
      const double offset = (m % 2) * 0.5;
      for (const double s : along)
        for (int q = 0; q < count; ++q) {
          const double angle = 2.0 * std::numbers::pi * (q + offset) / count;
          Vec3 radial;
          radial[u] = std::cos(angle);
          radial[v] = std::sin(angle);
          Vec3 x = c.center + r * radial;
          x[axis] = s;
          x = domain.wrap(x);
          bool behind_plane = false;
          for (const std::uint32_t p : planes)
            if (dot(x - walls[p].point, walls[p].normal) < 0.0) behind_plane = true;
          if (behind_plane) continue;
          out.position.push_back(x);
          out.normal.push_back(radial);
          out.wall.push_back(w);
        }
    }
  }
  return out;
}

}  // namespace laden::sph
