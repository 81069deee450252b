// A few doubles processed together, for the kernel factors of the fluid pair
// loop: two lanes of an SSE2 register on x86-64 (part of its baseline, so no
// special compiler flag), one plain double elsewhere. The kernels write their
// formulas once as templates over the number type (kernel.hpp); with double
// they are the scalar functions. Every operation is the correctly rounded
// IEEE one per lane, so a lane gives the same bits as the scalar code
// compiled without contraction. Why not leave it to the vectoriser: std::sqrt
// must set errno, and GCC 12 at -O3 keeps the kernels' piece selection as
// branches, so the loop is not vectorised.
#pragma once
#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace laden::sph {

// Scalar versions of the pack operations, so the kernel templates also work on double.
inline double pack_sqrt(double x) { return std::sqrt(x); }
inline double pack_max(double a, double b) { return b > a ? b : a; }
inline double pack_select(bool mask, double if_true, double if_false) { return mask ? if_true : if_false; }

#if defined(__SSE2__)

struct DoublePack {
  static constexpr int width = 2;
  __m128d v;

  DoublePack() : v(_mm_setzero_pd()) {}
  explicit DoublePack(__m128d value) : v(value) {}
  DoublePack(double value) : v(_mm_set1_pd(value)) {}  // NOLINT: broadcast, as for a scalar
  static DoublePack load(const double* p) { return DoublePack(_mm_loadu_pd(p)); }
  void store(double* p) const { _mm_storeu_pd(p, v); }
};

struct PackMask {
  __m128d v;
};

inline DoublePack operator+(DoublePack a, DoublePack b) { return DoublePack(_mm_add_pd(a.v, b.v)); }
inline DoublePack operator-(DoublePack a, DoublePack b) { return DoublePack(_mm_sub_pd(a.v, b.v)); }
inline DoublePack operator*(DoublePack a, DoublePack b) { return DoublePack(_mm_mul_pd(a.v, b.v)); }
inline DoublePack operator/(DoublePack a, DoublePack b) { return DoublePack(_mm_div_pd(a.v, b.v)); }
inline PackMask operator<(DoublePack a, DoublePack b) { return PackMask{_mm_cmplt_pd(a.v, b.v)}; }
inline DoublePack pack_sqrt(DoublePack x) { return DoublePack(_mm_sqrt_pd(x.v)); }
// max(a, b) as the scalar one: b where b > a, else a.
inline DoublePack pack_max(DoublePack a, DoublePack b) { return DoublePack(_mm_max_pd(b.v, a.v)); }
inline DoublePack pack_select(PackMask mask, DoublePack if_true, DoublePack if_false) {
  return DoublePack(_mm_or_pd(_mm_and_pd(mask.v, if_true.v), _mm_andnot_pd(mask.v, if_false.v)));
}

#else

struct DoublePack {
  static constexpr int width = 1;
  double v = 0.0;

  DoublePack() = default;
  DoublePack(double value) : v(value) {}  // NOLINT: broadcast, as for a scalar
  static DoublePack load(const double* p) { return DoublePack(*p); }
  void store(double* p) const { *p = v; }
};

inline DoublePack operator+(DoublePack a, DoublePack b) { return a.v + b.v; }
inline DoublePack operator-(DoublePack a, DoublePack b) { return a.v - b.v; }
inline DoublePack operator*(DoublePack a, DoublePack b) { return a.v * b.v; }
inline DoublePack operator/(DoublePack a, DoublePack b) { return a.v / b.v; }
inline bool operator<(DoublePack a, DoublePack b) { return a.v < b.v; }
inline DoublePack pack_sqrt(DoublePack x) { return std::sqrt(x.v); }
inline DoublePack pack_max(DoublePack a, DoublePack b) { return pack_max(a.v, b.v); }
inline DoublePack pack_select(bool mask, DoublePack if_true, DoublePack if_false) { return mask ? if_true : if_false; }

#endif

}  // namespace laden::sph
