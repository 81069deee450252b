// The halo of a rank's particles, built as LAMMPS's `comm` builds it: three
// axes in turn, each in both directions, the particles (owned, and the copies
// an earlier axis brought) within `depth` of a face sent to the neighbour
// across it, so edge and corner neighbours arrive without messages of their
// own. The DEM's spheres (dem/sphere_exchange.hpp) and the SPH fluid
// (sph/fluid_exchange.hpp) share it; each says how a particle is packed.
#pragma once
#include <cstdint>
#include <cstring>
#include <vector>

#include "byte_buffer.hpp"
#include "communicator.hpp"
#include "rank_grid.hpp"
#include "vec3.hpp"

namespace laden::parallel {

struct HaloSwap {
  int to = -1, from = -1;
  std::vector<std::uint32_t> send;   // indices sent
  std::size_t first = 0, count = 0;  // where the received copies lie
};

// position: the particles' positions, appended to by unpack as copies
// arrive; pack(i, writer) writes particle i whole, unpack(reader) appends one.
template <class Pack, class Unpack>
std::vector<HaloSwap> build_halo_swaps(const Communicator& comm, const RankGrid& grid, double depth,
                                       const std::vector<Vec3>& position, Pack&& pack, Unpack&& unpack) {
  std::vector<HaloSwap> swaps;
  const double pad = depth * (1.0 + 1e-9);
  for (int axis = 0; axis < 3; ++axis) {
    if (grid.counts()[axis] == 1) continue;
    const std::size_t present = position.size();  // owned and the halo of earlier axes
    const double lo = grid.box_lo(axis), hi = grid.box_hi(axis);
    for (int side : {-1, 1}) {
      HaloSwap swap;
      swap.to = grid.neighbour(axis, side);
      swap.from = grid.neighbour(axis, -side);
      if (swap.to >= 0)
        for (std::size_t i = 0; i < present; ++i) {
          const double x = position[i][axis];
          if (side < 0 ? x < lo + pad : x >= hi - pad) swap.send.push_back(static_cast<std::uint32_t>(i));
        }
      ByteWriter out;
      out.put(static_cast<std::uint64_t>(swap.send.size()));
      for (std::uint32_t i : swap.send) pack(i, out);
      const std::vector<char> in_bytes = comm.exchange(swap.to, out.take(), swap.from);
      swap.first = position.size();
      if (!in_bytes.empty()) {
        ByteReader in(in_bytes);
        swap.count = in.get<std::uint64_t>();
        for (std::size_t k = 0; k < swap.count; ++k) unpack(in);
      }
      swaps.push_back(std::move(swap));
    }
  }
  return swaps;
}

// New values of some per-particle arrays for the copies: one message each
// way per swap (both sides know the counts from the build). out and in are
// the caller's buffers, kept between steps.
template <class... Field>
void update_halo_swaps(const Communicator& comm, const std::vector<HaloSwap>& swaps, std::vector<char>& out,
                       std::vector<char>& in, std::vector<Field>&... fields) {
  constexpr std::size_t per_particle = (sizeof(Field) + ...);
  for (const HaloSwap& swap : swaps) {
    out.resize(swap.to >= 0 ? swap.send.size() * per_particle : 0);
    char* o = out.data();
    for (std::uint32_t i : swap.send)
      ((std::memcpy(o, &fields[i], sizeof(Field)), o += sizeof(Field)), ...);
    in.resize(swap.count * per_particle);
    comm.exchange(swap.to, out, swap.from, in);
    const char* r = in.data();
    for (std::size_t k = swap.first; k < swap.first + swap.count; ++k)
      ((std::memcpy(&fields[k], r, sizeof(Field)), r += sizeof(Field)), ...);
  }
}

}  // namespace laden::parallel
