// Loops and reductions shared by the FVM kernels. Reductions split the range
// into a fixed number of blocks, sum each block in order and then the blocks
// in order, so results are bit-identical whatever the thread count: a
// restarted run reproduces the uninterrupted one exactly.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>

namespace laden::fvm {

inline constexpr int reduction_blocks = 64;
// Loops over fewer items run on one thread: below this a parallel region costs
// more than it saves, and far more when the cores are shared.
inline constexpr std::size_t parallel_threshold = 50000;

template <class F>
double deterministic_sum(std::size_t n, F&& term) {
  std::array<double, reduction_blocks> partial{};
  const std::size_t block = (n + reduction_blocks - 1) / reduction_blocks;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int b = 0; b < reduction_blocks; ++b) {
    const std::size_t begin = b * block, end = std::min(n, begin + block);
    double s = 0.0;
    for (std::size_t i = begin; i < end; ++i) s += term(i);
    partial[b] = s;
  }
  double total = 0.0;
  for (double s : partial) total += s;
  return total;
}

// Runs term(i) for every i (it may write element i of arrays) and returns
// the deterministic sum of what it returns: a fused update-and-reduce pass.
template <class F>
double deterministic_for_sum(std::size_t n, F&& term) {
  return deterministic_sum(n, std::forward<F>(term));
}

template <class F>
double deterministic_max(std::size_t n, F&& term) {
  std::array<double, reduction_blocks> partial{};
  const std::size_t block = (n + reduction_blocks - 1) / reduction_blocks;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int b = 0; b < reduction_blocks; ++b) {
    const std::size_t begin = b * block, end = std::min(n, begin + block);
    double m = 0.0;
    for (std::size_t i = begin; i < end; ++i) m = std::max(m, term(i));
    partial[b] = m;
  }
  return *std::max_element(partial.begin(), partial.end());
}

}  // namespace laden::fvm
