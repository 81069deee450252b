// OpenMP work split used by the DEM loops: each thread gets one contiguous
// chunk [begin, end) of the index range (static schedule), and small ranges
// run serially without entering a parallel region at all, so a test with a few
// spheres does not pay the thread start-up on every step.
#pragma once
#include <cstddef>

#include <omp.h>

namespace laden::dem {

inline constexpr std::ptrdiff_t serial_below = 2048;

// body(begin, end) once per thread.
template <class Body>
void for_chunks(std::ptrdiff_t n, Body&& body) {
  if (n < serial_below || omp_get_max_threads() == 1) {
    body(std::ptrdiff_t{0}, n);
    return;
  }
#pragma omp parallel
  {
    const std::ptrdiff_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    body(n * t / nt, n * (t + 1) / nt);
  }
}

// result = combine over threads of body(begin, end). combine must be
// commutative and exact (max, or, integer sums) to keep results deterministic.
template <class Result, class Body, class Combine>
Result reduce_chunks(std::ptrdiff_t n, Result init, Body&& body, Combine&& combine) {
  if (n < serial_below || omp_get_max_threads() == 1) return combine(init, body(std::ptrdiff_t{0}, n));
  Result total = init;
#pragma omp parallel
  {
    const std::ptrdiff_t t = omp_get_thread_num(), nt = omp_get_num_threads();
    const Result mine = body(n * t / nt, n * (t + 1) / nt);
#pragma omp critical(laden_dem_reduce)
    total = combine(total, mine);
  }
  return total;
}

}  // namespace laden::dem
