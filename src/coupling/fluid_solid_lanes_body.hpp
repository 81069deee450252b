// The body of fluid_solid_lanes.hpp, included there once per lane width
// (LADEN_SPH_LANES_WIDTH, namespace LADEN_SPH_LANES_NAMESPACE, with the pack
// type and helpers of sph/pair_lanes.hpp): kernel_weights(). No include
// guard on purpose.

namespace laden::coupling::LADEN_SPH_LANES_NAMESPACE {

using namespace laden::sph::LADEN_SPH_LANES_NAMESPACE;

// W(|points[idx[l]] - x|) per lane (minimum image, as Domain::minimum_image);
// 0 at and beyond the support.
template <class K>
[[gnu::always_inline]] inline Real weights_of(const K& kernel, Real px, Real py, Real pz, const Vec3* points,
                                              const std::uint32_t* idx, const sph::PeriodicImages& images) {
  Real qx, qy, qz;
  for (int l = 0; l < width; ++l) {
    const Vec3& q = points[idx[l]];
    qx[l] = q.x;
    qy[l] = q.y;
    qz[l] = q.z;
  }
  const Real dx = image(qx - px, images.half[0], images.length[0]);
  const Real dy = image(qy - py, images.half[1], images.length[1]);
  const Real dz = image(qz - pz, images.half[2], images.length[2]);
  const Real r2 = (dx * dx + dy * dy) + dz * dz;
  return kernel.packed_value(pack_sqrt(Pack(r2))).v;
}

// The last, partial pack of an index list of length m from j: its indices
// (the first one repeated past m) and a mask of the lanes below m.
struct TailPack {
  std::uint32_t index[width];
  Real valid;
};
[[gnu::always_inline]] inline TailPack tail_pack(const std::uint32_t* index, std::size_t j, std::size_t m) {
  TailPack t;
  for (int l = 0; l < width; ++l) {
    t.index[l] = index[j + l < m ? j + l : j];
    t.valid[l] = j + l < m ? 1.0 : 0.0;
  }
  return t;
}

// w[j] = W(|points[index[j]] - x|), j < m.
template <class K>
void kernel_weights(const K& kernel, const Vec3& x, const Vec3* points, const std::uint32_t* index, std::size_t m,
                    const sph::PeriodicImages& images, double* w) {
  const Real px = Real{} + x.x, py = Real{} + x.y, pz = Real{} + x.z;
  std::size_t j = 0;
  for (; j + width <= m; j += width) store(w + j, weights_of(kernel, px, py, pz, points, index + j, images));
  if (j < m) {
    const TailPack tail = tail_pack(index, j, m);
    const Real last = weights_of(kernel, px, py, pz, points, tail.index, images);
    for (int l = 0; j + l < m; ++l) w[j + l] = last[l];
  }
}

// The sums of the sampling at one solid x over its fluid partners index[j],
// j < m (sph_solid_sampling.hpp): with w_j = V_j W(|x_j - x|),
// weight = sum w_j, fraction = sum w_j eps_j, velocity = sum w_j u_j; each
// w_j is stored in stored[j].
template <class K>
SampleSums sample_sums(const K& kernel, const Vec3& x, const Vec3* points, const std::uint32_t* index, std::size_t m,
                       const sph::PeriodicImages& images, const double* volume, const double* eps,
                       const Vec3* velocity, double* stored) {
  const Real px = Real{} + x.x, py = Real{} + x.y, pz = Real{} + x.z;
  Real weight{}, fraction{}, ux{}, uy{}, uz{};
  const auto add = [&](const std::uint32_t* idx, Real W) {
    Real V, e, vx, vy, vz;
    for (int l = 0; l < width; ++l) {
      V[l] = volume[idx[l]];
      e[l] = eps[idx[l]];
      const Vec3& u = velocity[idx[l]];
      vx[l] = u.x;
      vy[l] = u.y;
      vz[l] = u.z;
    }
    const Real w = V * W;
    weight += w;
    fraction += w * e;
    ux += w * vx;
    uy += w * vy;
    uz += w * vz;
    return w;
  };
  std::size_t j = 0;
  for (; j + width <= m; j += width)
    store(stored + j, add(index + j, weights_of(kernel, px, py, pz, points, index + j, images)));
  if (j < m) {
    const TailPack tail = tail_pack(index, j, m);
    const Real w = add(tail.index, tail.valid * weights_of(kernel, px, py, pz, points, tail.index, images));
    for (int l = 0; j + l < m; ++l) stored[j + l] = w[l];
  }
  SampleSums sums;
  sums.weight = sum(weight);
  sums.fraction = sum(fraction);
  sums.velocity = Vec3{sum(ux), sum(uy), sum(uz)};
  return sums;
}

}  // namespace laden::coupling::LADEN_SPH_LANES_NAMESPACE
