#include "fvm_checkpoint.hpp"

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::run {

void save_fvm_state(io::CheckpointWriter& out, const fvm::FvmSolver& solver) {
  const fvm::FlowState& s = solver.state();
  out.tag("fvm-fluid");
  for (int a = 0; a < 3; ++a) out.value<std::int32_t>(solver.grid().n(a));
  out.value(s.time);
  out.value(s.steps);
  out.value(s.last_dt);
  for (const auto& u : s.velocity) out.array(u);
  out.array(s.pressure);
  out.array(s.fluid_fraction);
  out.array(s.fluid_fraction_old);
  out.array(s.pending_fluid_fraction);
  out.array(s.source_explicit);
  out.array(s.source_implicit);
}

void load_fvm_state(io::CheckpointReader& in, fvm::FvmSolver& solver) {
  in.tag("fvm-fluid");
  std::array<int, 3> cells{};
  for (int a = 0; a < 3; ++a) cells[a] = in.value<std::int32_t>();
  if (cells != solver.grid().cells())
    throw InputError(fmt::format("checkpoint holds a {} x {} x {} grid, the case sets up {} x {} x {} (fvm.cells)",
                                 cells[0], cells[1], cells[2], solver.grid().n(0), solver.grid().n(1),
                                 solver.grid().n(2)));
  fvm::FlowState s;
  s.time = in.value<double>();
  s.steps = in.value<std::uint64_t>();
  s.last_dt = in.value<double>();
  for (auto& u : s.velocity) u = in.array<double>();
  s.pressure = in.array<double>();
  s.fluid_fraction = in.array<double>();
  s.fluid_fraction_old = in.array<double>();
  s.pending_fluid_fraction = in.array<double>();
  s.source_explicit = in.array<Vec3>();
  s.source_implicit = in.array<double>();
  solver.restore(std::move(s));
}

}  // namespace laden::run
