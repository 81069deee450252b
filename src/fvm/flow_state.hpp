// The state of the FVM fluid that a checkpoint must hold for an exact restart.
// Padded arrays follow Grid's layout; sources are compact (one per cell).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "vec3.hpp"

namespace laden::fvm {

struct FlowState {
  double time = 0.0;
  std::uint64_t steps = 0;
  double last_dt = 0.0;  // limits the growth of the next time step
  std::array<std::vector<double>, 3> velocity;  // padded, face-normal components, m/s
  std::vector<double> pressure;                 // padded, cell centres, Pa
  std::vector<double> fluid_fraction;           // padded, eps at the current time level
  std::vector<double> fluid_fraction_old;       // padded, eps one step earlier
  std::vector<double> pending_fluid_fraction;   // compact, eps for the next step (empty: unchanged)
  std::vector<Vec3> source_explicit;            // compact, N/m^3 (momentum source of eq:fvm_momentum)
  std::vector<double> source_implicit;          // compact, K >= 0: source term -K u, kg/(m^3 s)
};

}  // namespace laden::fvm
