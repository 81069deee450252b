// The pack type of pair_lanes.hpp, included there once per lane width
// (LADEN_SPH_LANES_WIDTH, namespace LADEN_SPH_LANES_NAMESPACE), outside any
// target pragma: the kernels' templates (kernel.hpp, compiled for the
// baseline) take it as their number type, so its operations are plain GCC
// vector arithmetic that takes the instruction set of the function it is
// inlined into. No include guard on purpose.

namespace laden::sph::LADEN_SPH_LANES_NAMESPACE {

inline constexpr int width = LADEN_SPH_LANES_WIDTH;
using Real = double __attribute__((vector_size(8 * width)));
using Bits = std::int64_t __attribute__((vector_size(8 * width)));

// What kernel.hpp's gradient_over_r needs of a number type.
struct Pack {
  Real v;
  Pack() : v(Real{}) {}
  Pack(Real value) : v(value) {}                  // NOLINT: the lanes themselves
  Pack(double value) : v(Real{} + value) {}       // NOLINT: broadcast, as for a scalar
};
struct PackBits {
  Bits v;
};
[[gnu::always_inline]] inline Pack operator+(Pack a, Pack b) { return a.v + b.v; }
[[gnu::always_inline]] inline Pack operator-(Pack a, Pack b) { return a.v - b.v; }
[[gnu::always_inline]] inline Pack operator*(Pack a, Pack b) { return a.v * b.v; }
[[gnu::always_inline]] inline Pack operator/(Pack a, Pack b) { return a.v / b.v; }
[[gnu::always_inline]] inline PackBits operator<(Pack a, Pack b) { return {a.v < b.v}; }
[[gnu::always_inline]] inline Pack pack_max(Pack a, Pack b) { return b.v > a.v ? b.v : a.v; }
[[gnu::always_inline]] inline Pack pack_select(PackBits mask, Pack if_true, Pack if_false) {
  return mask.v ? if_true.v : if_false.v;
}
}  // namespace laden::sph::LADEN_SPH_LANES_NAMESPACE
