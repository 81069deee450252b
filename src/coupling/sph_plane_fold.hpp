// The SPH coupling kernel folded at DEM-only planes (walls[].fluid = "none",
// a distributor plate or a screen) for what a solid reads from the fluid and
// gives back to it: the spheres rest on such a plane and the fluid passes it,
// so without a fold the bottom spheres sample the clear fluid beyond the
// plate (their eps and velocity diluted by it) and put part of their
// reaction into it. As the smoothed FVM mapping does
// (porosity_smoothed_kernel.hpp), the part of a solid's kernel beyond the
// plane is mirrored back to the solid's side. For a solid i within the
// support of a plane, with signed distances d_i and d_a = d_i + n . (r_a - r_i)
// of the fluid particle a (r_a - r_i the minimum image),
//   W~_ai = W(|r_a - r_i|) + W(|r_a - r_i'|)   for d_a d_i >= 0,
//   W~_ai = 0                                  for d_a d_i < 0,
// with |r_a - r_i'|^2 = |r_a - r_i|^2 + 4 d_a d_i (i' the image of i in the
// plane). The integral of W~ over the solid's side is that of W over all
// space. The sampling at the solid and the distribution of F_int
// (eq:f_int_S-F) share W~, so the momentum exchange balances. The fluid's own
// fraction eps_a (eq:fluid-fraction) is not folded: a folded eps_a jumps at
// the plate (from the bed's value to 1), fluid particles cross the plate,
// and their density rho_bar_a / eps_a jumps with it (the SPH Ergun bed
// stopped on the density guard 0.05 s in, a particle 0.015 mm below the
// plate at 589 kg/m^3). The mirrored distance is never shorter than the
// direct one, so the fluid-solid pair list (every pair within the support)
// already holds every pair the fold needs. Planes closer than the support to
// each other would need more folds; each plane is folded once.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "domain.hpp"
#include "kernel.hpp"

namespace laden::coupling {

class DemOnlyPlaneFold {
 public:
  DemOnlyPlaneFold(const Domain& domain, double support);

  bool empty() const { return planes_.empty(); }
  // Whether a solid at x lies within the support of a DEM-only plane.
  bool near(const Vec3& x) const { return near_planes(x).count > 0; }
  // W~_ai from W_ai = w for the fluid particle at r_a - r_i = delta (minimum
  // image) of a solid at x.
  template <class K>
  double folded(const K& kernel, double w, const Vec3& delta, const Vec3& x) const {
    return folded(kernel, w, delta, near_planes(x));
  }
  // w[j] = W_ai of the fluid partners index[j] of a solid at x, rewritten as W~_ai.
  template <class K>
  void fold(const K& kernel, const Vec3& x, const Vec3* fluid, const std::uint32_t* index, std::size_t m,
            double* w) const {
    const NearPlanes near = near_planes(x);  // once per solid, not once per pair
    if (near.count == 0) return;
    for (std::size_t j = 0; j < m; ++j)
      w[j] = folded(kernel, w[j], domain_.minimum_image(fluid[index[j]] - x), near);
  }

 private:
  struct Plane {
    Vec3 point, normal;
    int periodic_axis = -1;  // the normal is this periodic axis: distances are wrapped
    double length = 0.0;     // of that axis
  };
  // The planes within the support of one solid and its signed distances d_i
  // to them (a solid near more than max_near of them is not a case the fold
  // serves: the planes would be closer than the support to each other).
  static constexpr int max_near = 4;
  struct NearPlanes {
    int count = 0;
    Vec3 normal[max_near];
    double distance[max_near] = {};
  };
  NearPlanes near_planes(const Vec3& x) const;
  template <class K>
  double folded(const K& kernel, double w, const Vec3& delta, const NearPlanes& near) const {
    for (int p = 0; p < near.count; ++p) {
      const double d_i = near.distance[p];
      const double d_a = d_i + dot(near.normal[p], delta);
      if (d_a * d_i < 0.0) return 0.0;
      const double mirrored2 = dot(delta, delta) + 4.0 * d_a * d_i;
      if (mirrored2 < support_ * support_) w += kernel.value(std::sqrt(mirrored2));
    }
    return w;
  }

  Domain domain_;
  double support_;
  std::vector<Plane> planes_;
};

}  // namespace laden::coupling
