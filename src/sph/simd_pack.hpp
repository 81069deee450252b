// The scalar versions of the pack operations that the kernels' templates
// (kernel.hpp) use, so those templates work on double as on the lane packs
// of pair_lanes_pack.hpp (which bring their own overloads, found by argument-
// dependent lookup). Why the kernels are written for packs at all: std::sqrt
// must set errno, and GCC 12 at -O3 keeps the kernels' piece selection as
// branches, so the pair loops would not be vectorised.
#pragma once
#include <cmath>

namespace laden::sph {

inline double pack_sqrt(double x) { return std::sqrt(x); }
inline double pack_max(double a, double b) { return b > a ? b : a; }
inline double pack_select(bool mask, double if_true, double if_false) { return mask ? if_true : if_false; }

}  // namespace laden::sph
