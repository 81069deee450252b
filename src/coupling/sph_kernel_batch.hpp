// Kernel values W(r) of a batch of squared distances, DoublePack::width pairs
// per instruction (one square root per pair, no division, no branch), for
// the fluid-solid loops of the coupling: they gather the squared distances of
// one particle's partners first, then evaluate the kernel for all of them.
// Entries at or beyond the support get 0.
#pragma once
#include <cstddef>
#include <vector>

#include "kernel.hpp"
#include "simd_pack.hpp"

namespace laden::coupling {

template <class K>
void kernel_values(const K& kernel, const double* r2, double* w, std::size_t count) {
  using Pack = sph::DoublePack;
  std::size_t j = 0;
  for (; j + Pack::width <= count; j += Pack::width)
    kernel.packed_value(sph::pack_sqrt(Pack::load(r2 + j))).store(w + j);
  for (; j < count; ++j) w[j] = kernel.packed_value(std::sqrt(r2[j]));
}

// One thread's scratch of squared distances and values.
struct KernelBatch {
  std::vector<double> r2, w;
  void reserve(std::size_t size) {
    if (r2.size() < size) r2.resize(size), w.resize(size);
  }
};

}  // namespace laden::coupling
