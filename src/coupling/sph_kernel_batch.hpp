// One thread's scratch for the fluid-solid loops of the coupling: the kernel
// weights of one point's partners (fluid_solid_lanes.hpp), computed for the
// whole batch before they are summed.
#pragma once
#include <cstddef>
#include <vector>

namespace laden::coupling {

struct KernelBatch {
  std::vector<double> w;
  void reserve(std::size_t size) {
    if (w.size() < size) w.resize(size);
  }
};

}  // namespace laden::coupling
