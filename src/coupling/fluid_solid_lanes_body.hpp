// The body of fluid_solid_lanes.hpp, included there once per lane width
// (LADEN_SPH_LANES_WIDTH, namespace LADEN_SPH_LANES_NAMESPACE, with the pack
// type and helpers of sph/pair_lanes.hpp): kernel_weights(). No include
// guard on purpose.

namespace laden::coupling::LADEN_SPH_LANES_NAMESPACE {

using namespace laden::sph::LADEN_SPH_LANES_NAMESPACE;

// w[j] = W(|points[index[j]] - x|) (minimum image, as Domain::minimum_image),
// j < m; 0 at and beyond the support.
template <class K>
void kernel_weights(const K& kernel, const Vec3& x, const Vec3* points, const std::uint32_t* index, std::size_t m,
                    const sph::PeriodicImages& images, double* w) {
  const Real px = Real{} + x.x, py = Real{} + x.y, pz = Real{} + x.z;
  const auto pack_of = [&](const std::uint32_t* idx) {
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
  };
  std::size_t j = 0;
  for (; j + width <= m; j += width) store(w + j, pack_of(index + j));
  if (j < m) {
    std::uint32_t tail[width];
    for (int l = 0; l < width; ++l) tail[l] = index[j + l < m ? j + l : j];
    const Real last = pack_of(tail);
    for (int l = 0; j + l < m; ++l) w[j + l] = last[l];
  }
}

}  // namespace laden::coupling::LADEN_SPH_LANES_NAMESPACE
