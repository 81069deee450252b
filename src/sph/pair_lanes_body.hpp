// The body of pair_lanes.hpp, included there once per lane width
// (LADEN_SPH_LANES_WIDTH, namespace LADEN_SPH_LANES_NAMESPACE) after the pack
// type of pair_lanes_pack.hpp: particle_range(), one thread's share of the
// fluid pair loop with the pair terms of pair_terms.hpp evaluated `width`
// pairs at a time. No include guard on purpose.

namespace laden::sph::LADEN_SPH_LANES_NAMESPACE {

[[gnu::always_inline]] inline Pack pack_sqrt(Pack x) {
#if !LADEN_X86_LANES
  Real out;  // correctly rounded per lane, like the instructions below
  for (int l = 0; l < width; ++l) out[l] = __builtin_sqrt(x.v[l]);
  return Pack(out);
#elif LADEN_SPH_LANES_WIDTH == 8
  return Pack((Real)_mm512_mask_sqrt_pd((__m512d)x.v, 0xff, (__m512d)x.v));  // _mm512_sqrt_pd: a false -Wmaybe-uninitialized in GCC 12
#elif LADEN_SPH_LANES_WIDTH == 4
  return Pack((Real)_mm256_sqrt_pd((__m256d)x.v));
#else
  return Pack((Real)_mm_sqrt_pd((__m128d)x.v));
#endif
}

[[gnu::always_inline]] inline Real load(const double* p) {
  Real out;
  __builtin_memcpy(&out, p, sizeof out);
  return out;
}
[[gnu::always_inline]] inline void store(double* p, Real x) { __builtin_memcpy(p, &x, sizeof x); }
[[gnu::always_inline]] inline double sum(Real x) {
  double s = x[0];
  for (int l = 1; l < width; ++l) s += x[l];
  return s;
}

// The minimum image of a component d along an axis (PeriodicImages).
[[gnu::always_inline]] inline Real image(Real d, double half, double length) {
  const Real up = d > half ? Real{} + length : Real{};
  const Real down = d < -half ? Real{} + length : Real{};
  return (d - up) + down;
}

// The partner fields the pair terms read, one lane per pair.
struct Partners {
  Real vx, vy, vz, p_rho2, inverse_density, mass, physical_density, fluid_fraction;
};

// PairInput from velocity.x to fluid_fraction is eight consecutive doubles.
static_assert(offsetof(PairInput, pressure_over_density2) == offsetof(PairInput, velocity) + 3 * sizeof(double));
static_assert(offsetof(PairInput, fluid_fraction) == offsetof(PairInput, velocity) + 7 * sizeof(double));

#if LADEN_SPH_LANES_WIDTH >= 4
// Four doubles; the packs of four and eight lanes are built from these.
using Quad = double __attribute__((vector_size(32)));
using QuadBits = std::int64_t __attribute__((vector_size(32)));
[[gnu::always_inline]] inline Quad load_quad(const double* p) {
  Quad out;
  __builtin_memcpy(&out, p, sizeof out);
  return out;
}
// Lanes of (a, b) picked by index (0-3: a, 4-7: b): GCC's and Clang's builtins.
#if defined(__clang__)
#define LADEN_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shufflevector(a, b, i0, i1, i2, i3)
#else
#define LADEN_SHUFFLE4(a, b, i0, i1, i2, i3) __builtin_shuffle(a, b, QuadBits{i0, i1, i2, i3})
#endif
// Rows r[0..3] of a 4 x 4 block to its columns c[0..3].
[[gnu::always_inline]] inline void transpose(const Quad* r, Quad* c) {
  const Quad t0 = LADEN_SHUFFLE4(r[0], r[1], 0, 4, 2, 6);
  const Quad t1 = LADEN_SHUFFLE4(r[0], r[1], 1, 5, 3, 7);
  const Quad t2 = LADEN_SHUFFLE4(r[2], r[3], 0, 4, 2, 6);
  const Quad t3 = LADEN_SHUFFLE4(r[2], r[3], 1, 5, 3, 7);
  c[0] = LADEN_SHUFFLE4(t0, t2, 0, 1, 4, 5);
  c[1] = LADEN_SHUFFLE4(t1, t3, 0, 1, 4, 5);
  c[2] = LADEN_SHUFFLE4(t0, t2, 2, 3, 6, 7);
  c[3] = LADEN_SHUFFLE4(t1, t3, 2, 3, 6, 7);
}
// Quad g (of width / 4) of a pack, and a pack from its quads.
[[gnu::always_inline]] inline Quad quad(Real x, int g) {
#if LADEN_SPH_LANES_WIDTH == 8
  return g == 0 ? __builtin_shufflevector(x, x, 0, 1, 2, 3) : __builtin_shufflevector(x, x, 4, 5, 6, 7);
#else
  (void)g;
  return x;
#endif
}
[[gnu::always_inline]] inline Real from_quads(const Quad* q) {
#if LADEN_SPH_LANES_WIDTH == 8
  return __builtin_shufflevector(q[0], q[1], 0, 1, 2, 3, 4, 5, 6, 7);
#else
  return q[0];
#endif
}
// Four consecutive fields from `offset` doubles into each of base[b[l]]
// (stride `Stride` bytes), one pack per field: two loads per four lanes
// and a transpose.
template <class T>
[[gnu::always_inline]] inline void gather_fields(const T* base, const std::uint32_t* b, std::size_t offset,
                                                 Real* field) {
  Quad columns[width / 4][4];
  for (int g = 0; g < width / 4; ++g) {
    Quad rows[4];
    for (int l = 0; l < 4; ++l) rows[l] = load_quad(reinterpret_cast<const double*>(base + b[4 * g + l]) + offset);
    transpose(rows, columns[g]);
  }
  for (int f = 0; f < 4; ++f) {
    Quad parts[width / 4];
    for (int g = 0; g < width / 4; ++g) parts[g] = columns[g][f];
    field[f] = from_quads(parts);
  }
}
#endif

[[gnu::always_inline]] inline Partners gather(const PairInput* in, const std::uint32_t* b) {
  Partners p;
#if LADEN_SPH_LANES_WIDTH >= 4
  constexpr std::size_t velocity = offsetof(PairInput, velocity) / sizeof(double);
  Real lo[4], hi[4];
  gather_fields(in, b, velocity, lo);
  gather_fields(in, b, velocity + 4, hi);
  p.vx = lo[0], p.vy = lo[1], p.vz = lo[2], p.p_rho2 = lo[3];
  p.inverse_density = hi[0], p.mass = hi[1], p.physical_density = hi[2], p.fluid_fraction = hi[3];
#else
  for (int l = 0; l < width; ++l) {
    const PairInput& q = in[b[l]];
    p.vx[l] = q.velocity.x;
    p.vy[l] = q.velocity.y;
    p.vz[l] = q.velocity.z;
    p.p_rho2[l] = q.pressure_over_density2;
    p.inverse_density[l] = q.inverse_density;
    p.mass[l] = q.mass;
    p.physical_density[l] = q.physical_density;
    p.fluid_fraction[l] = q.fluid_fraction;
  }
#endif
  return p;
}

// rates[b[l]] += (ax, ay, az, density_rate) of lane l, lane after lane (a
// partner may appear twice in one pack: the padding).
[[gnu::always_inline]] inline void scatter_add(PairRate* rates, const std::uint32_t* b, Real ax, Real ay, Real az,
                                               Real drho) {
  static_assert(sizeof(PairRate) == 4 * sizeof(double));
#if LADEN_SPH_LANES_WIDTH >= 4
  for (int g = 0; g < width / 4; ++g) {
    const Quad rows[4] = {quad(ax, g), quad(ay, g), quad(az, g), quad(drho, g)};
    Quad lane[4];
    transpose(rows, lane);
    for (int l = 0; l < 4; ++l) {
      double* slot = &rates[b[4 * g + l]].acceleration.x;
      const Quad sum = load_quad(slot) + lane[l];
      __builtin_memcpy(slot, &sum, sizeof sum);
    }
  }
#else
  for (int l = 0; l < width; ++l) {
    PairRate& r = rates[b[l]];
    r.acceleration.x += ax[l];
    r.acceleration.y += ay[l];
    r.acceleration.z += az[l];
    r.density_rate += drho[l];
  }
#endif
}

#if LADEN_SPH_LANES_WIDTH >= 4 && LADEN_X86_LANES
// The lane orders that move the selected doubles (as pairs of 32-bit lanes)
// or 32-bit indices of a 4-lane pack to its front, for each 4-bit mask.
struct CompactionTable {
  alignas(32) std::int32_t doubles[16][8];
  alignas(32) std::int32_t indices[16][8];
};
constexpr CompactionTable make_compaction_table() {
  CompactionTable t{};
  for (int mask = 0; mask < 16; ++mask) {
    int out = 0;
    for (int l = 0; l < 4; ++l)
      if (mask & (1 << l)) {
        t.doubles[mask][2 * out] = 2 * l;
        t.doubles[mask][2 * out + 1] = 2 * l + 1;
        t.indices[mask][out] = l;
        ++out;
      }
  }
  return t;
}
inline constexpr CompactionTable compaction = make_compaction_table();

// Step 1 of particle_range for the whole packs of candidates [k, end):
// distances of `width` candidates at a time, the ones inside the support
// moved to the front of the pack and stored at the batch's end (a full pack
// is written: the batch has a pack of slack). Returns the batch's new size;
// the scalar loop takes the remaining candidates.
[[gnu::always_inline]] inline std::size_t inside_support_packs(const Vec3& xa, const std::uint32_t* partner,
                                                               std::uint32_t& k, std::uint32_t end, const PairInput* in,
                                                               const PeriodicImages& images, double support2,
                                                               std::uint32_t* bp, double* bx, double* by, double* bz,
                                                               double* br2) {
  std::size_t m = 0;
  const Real pax = Real{} + xa.x, pay = Real{} + xa.y, paz = Real{} + xa.z;
  constexpr std::size_t position = offsetof(PairInput, position) / sizeof(double);
  for (; k + width <= end; k += width) {
    const std::uint32_t* b = partner + k;
    Real x[4];
    gather_fields(in, b, position, x);
    const Real dx = image(pax - x[0], images.half[0], images.length[0]);
    const Real dy = image(pay - x[1], images.half[1], images.length[1]);
    const Real dz = image(paz - x[2], images.half[2], images.length[2]);
    const Real r2 = (dx * dx + dy * dy) + dz * dz;
#if LADEN_SPH_LANES_WIDTH == 8
    const __mmask8 mask = _mm512_cmp_pd_mask((__m512d)r2, _mm512_set1_pd(support2), _CMP_LT_OQ);
    const auto compact = [&](Real v, double* to) { _mm512_storeu_pd(to + m, _mm512_maskz_compress_pd(mask, (__m512d)v)); };
    compact(dx, bx);
    compact(dy, by);
    compact(dz, bz);
    compact(r2, br2);
    const __m256i indices = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(b));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(bp + m), _mm256_maskz_compress_epi32(mask, indices));
    m += static_cast<std::size_t>(__builtin_popcount(mask));
#else
    const int mask = _mm256_movemask_pd((__m256d)(r2 < support2));
    const __m256i order = _mm256_load_si256(reinterpret_cast<const __m256i*>(compaction.doubles[mask]));
    const auto compact = [&](Real v, double* to) {
      _mm256_storeu_pd(to + m, _mm256_castsi256_pd(_mm256_permutevar8x32_epi32(_mm256_castpd_si256((__m256d)v), order)));
    };
    compact(dx, bx);
    compact(dy, by);
    compact(dz, bz);
    compact(r2, br2);
    const __m256i indices = _mm256_castsi128_si256(_mm_loadu_si128(reinterpret_cast<const __m128i*>(b)));
    const __m256i index_order = _mm256_load_si256(reinterpret_cast<const __m256i*>(compaction.indices[mask]));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(bp + m),
                     _mm256_castsi256_si128(_mm256_permutevar8x32_epi32(indices, index_order)));
    m += static_cast<std::size_t>(__builtin_popcount(mask));
#endif
  }
  return m;
}
#endif

// Particles [lo, hi) of the half list: for each, (1) its partners inside the
// support into the batch, without a branch, padded to whole packs with
// pairs that add exactly nothing (the particle itself, d = 0); (2) per pack,
// the kernel factors and the pair terms of pair_terms.hpp (eq:continuity-SPH,
// eq:momentum-SPH, delta-SPH, artificial viscosity), to a (in lanes,
// summed at the end) and to each partner; (3) in the same packs, the
// wall-gradient sums, where a or the partner is near a wall.
template <bool with_diffusion, bool with_gradient, class K>
void particle_range(const K& kernel, const PairLoopContext& c, std::size_t lo, std::size_t hi) {
  const std::uint32_t* const start = c.start;
  const std::uint32_t* const partner = c.partner;
  const PairInput* const in = c.in;
  PairRate* const rates = c.rates;
  std::uint32_t* const bp = c.batch_partner;
  double* const bx = c.batch_dx;
  double* const by = c.batch_dy;
  double* const bz = c.batch_dz;
  double* const br2 = c.batch_r2;
  const double support2 = c.support2, nu = c.nu, delta2 = c.delta2, r_floor = c.r_floor;
  const bool any_periodic = c.any_periodic;
  bool periodic[3];
  double length[3];
  for (int axis = 0; axis < 3; ++axis) periodic[axis] = c.periodic[axis], length[axis] = c.length[axis];
  const double diffusion_coefficient = c.diffusion.coefficient;
  const Vec3 hydrostatic = c.diffusion.hydrostatic;
  const double artificial_coefficient = c.artificial.coefficient, eta2 = c.artificial.eta2;
  const bool with_artificial = artificial_coefficient > 0.0;
#if LADEN_SPH_LANES_WIDTH >= 4 && LADEN_X86_LANES
  PeriodicImages images;
  for (int axis = 0; axis < 3; ++axis)
    images.set(axis, c.any_periodic && c.periodic[axis], c.length[axis]);
#endif

  for (std::size_t a = lo; a < hi; ++a) {
    const PairInput pa = in[a];
    // 1. The partners inside the support.
    std::size_t m = 0;
    std::uint32_t k = start[a];
    const std::uint32_t end = start[a + 1];
#if LADEN_SPH_LANES_WIDTH >= 4 && LADEN_X86_LANES
    m = inside_support_packs(pa.position, partner, k, end, in, images, support2, bp, bx, by, bz, br2);
#endif
    for (; k < end; ++k) {
      const std::uint32_t b = partner[k];
      Vec3 d = pa.position - in[b].position;
      if (any_periodic)
        for (int axis = 0; axis < 3; ++axis) {
          if (!periodic[axis]) continue;
          if (d[axis] > 0.5 * length[axis]) d[axis] -= length[axis];
          else if (d[axis] < -0.5 * length[axis]) d[axis] += length[axis];
        }
      const double r2 = norm2(d);
      bp[m] = b;
      bx[m] = d.x;
      by[m] = d.y;
      bz[m] = d.z;
      br2[m] = r2;
      m += r2 < support2 ? 1 : 0;
    }
    if (m == 0) continue;
    for (std::size_t j = m; j % width != 0; ++j) {
      bp[j] = static_cast<std::uint32_t>(a);
      bx[j] = by[j] = bz[j] = 0.0;
      br2[j] = support2;
    }
    // 2. Packs of pairs.
    const Real vax = Real{} + pa.velocity.x, vay = Real{} + pa.velocity.y, vaz = Real{} + pa.velocity.z;
    Real sum_ax{}, sum_ay{}, sum_az{}, sum_drho{};
    // 3. The wall-gradient sums (GradientSums), where either side of a pair
    // is near a wall: a's side summed in lanes, the partners' added lane by
    // lane to their rows; each side weighted by the other side's volume.
    [[maybe_unused]] bool near = false;
    [[maybe_unused]] std::int32_t qa = -1;
    [[maybe_unused]] double p_a = 0.0, volume_a = 0.0;
    [[maybe_unused]] Real gG[3] = {}, gM[6] = {};
    if constexpr (with_gradient) {
      near = c.near_wall[a] != 0;
      qa = c.wall_index[a];
      const double rho_a = pa.superficial_density();
      p_a = pa.pressure_over_density2 * rho_a * rho_a;
      volume_a = pa.mass * pa.inverse_density;
    }
    for (std::size_t j = 0; j < m; j += width) {
      const Partners pb = gather(in, bp + j);
      const Real dx = load(bx + j), dy = load(by + j), dz = load(bz + j), r2 = load(br2 + j);
      // Kernel factors: one square root and one division per pair.
      const Pack r = pack_sqrt(Pack(r2));
      const Pack r_safe = pack_max(r, Pack(r_floor));
      const Real denominator = r2 + delta2;
      const Real inverse = 1.0 / (r_safe.v * denominator);
      const Real F = kernel.gradient_over_r(r, Pack(denominator * inverse)).v;
      const Real viscous_F = F * (r2 * r_safe.v * inverse);
      // eq:continuity-SPH
      const Real ux = vax - pb.vx, uy = vay - pb.vy, uz = vaz - pb.vz;
      const Real u_dot_d = ux * dx + uy * dy + uz * dz;
      const Real u_dot_grad = F * u_dot_d;
      sum_drho += pb.mass * u_dot_grad;
      Real drho_b = pa.mass * u_dot_grad;
      if constexpr (with_diffusion) {
        const Real eps_ab = 0.5 * (pa.fluid_fraction + pb.fluid_fraction);
        const Real psi = diffusion_coefficient * eps_ab * F *
                         (pa.physical_density - pb.physical_density -
                          (hydrostatic.x * dx + hydrostatic.y * dy + hydrostatic.z * dz));
        sum_drho += pb.mass * pb.inverse_density * psi;
        drho_b -= (pa.mass * pa.inverse_density) * psi;
      }
      // eq:momentum-SPH
      Real pressure = -(pa.pressure_over_density2 + pb.p_rho2) * F;
      if (with_artificial) {
        const Real mean_density =
            0.5 * (pa.superficial_density() + pb.fluid_fraction * pb.physical_density);
        const Real term = artificial_coefficient * u_dot_d / ((r2 + eta2) * mean_density) * F;  // -Pi_ab F
        pressure += u_dot_d < 0.0 ? term : Real{};
      }
      const Real viscous = nu * (pa.inverse_density + pb.inverse_density) * viscous_F;
      const Real sx = pressure * dx + viscous * ux, sy = pressure * dy + viscous * uy, sz = pressure * dz + viscous * uz;
      sum_ax += pb.mass * sx;
      sum_ay += pb.mass * sy;
      sum_az += pb.mass * sz;
      scatter_add(rates, bp + j, -pa.mass * sx, -pa.mass * sy, -pa.mass * sz, drho_b);
      if constexpr (with_gradient) {
        if (!near) continue;
        const Real rho_b = pb.fluid_fraction * pb.physical_density;
        const Real p_diff = pb.p_rho2 * rho_b * rho_b - p_a;  // p_b - p_a
        const Real dd[6] = {dx * dx, dx * dy, dx * dz, dy * dy, dy * dz, dz * dz};
        if (qa >= 0) {
          const Real w = -(pb.mass * pb.inverse_density) * F;
          const Real wp = w * p_diff;
          gG[0] -= wp * dx;
          gG[1] -= wp * dy;
          gG[2] -= wp * dz;
          for (int e = 0; e < 6; ++e) gM[e] += w * dd[e];
        }
        std::int32_t qb[width];
        bool any = false;
        for (int l = 0; l < width; ++l) {
          qb[l] = j + l < m ? c.wall_index[bp[j + l]] : -1;  // not the padding
          any = any || qb[l] >= 0;
        }
        if (!any) continue;
        const Real w = (-volume_a) * F;
        const Real wp = w * p_diff;
        double values[9][width];
        store(values[0], -(wp * dx));
        store(values[1], -(wp * dy));
        store(values[2], -(wp * dz));
        for (int e = 0; e < 6; ++e) store(values[3 + e], w * dd[e]);
        for (int l = 0; l < width; ++l) {
          if (qb[l] < 0) continue;
          GradientSums& g = c.gradients[qb[l]];
          for (int e = 0; e < 3; ++e) g.G[e] += values[e][l];
          for (int e = 0; e < 6; ++e) g.M[e] += values[3 + e][l];
        }
      }
    }
    PairRate& rate_a = rates[a];
    rate_a.acceleration.x += sum(sum_ax);
    rate_a.acceleration.y += sum(sum_ay);
    rate_a.acceleration.z += sum(sum_az);
    rate_a.density_rate += sum(sum_drho);
    if constexpr (with_gradient) {
      if (qa >= 0) {
        GradientSums& g = c.gradients[qa];
        for (int e = 0; e < 3; ++e) g.G[e] += sum(gG[e]);
        for (int e = 0; e < 6; ++e) g.M[e] += sum(gM[e]);
      }
    }
  }
}

}  // namespace laden::sph::LADEN_SPH_LANES_NAMESPACE
