#include "sphere_exchange.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "byte_buffer.hpp"
#include "halo_swaps.hpp"

namespace laden::dem {

namespace {

using parallel::ByteReader;
using parallel::ByteWriter;

void pack_sphere(ParticleStore& p, std::size_t i, ByteWriter& out) {
  p.visit_sphere_arrays([&](auto& field) { out.put(field[i]); });
}

void unpack_sphere(ParticleStore& p, ByteReader& in) {
  p.visit_sphere_arrays([&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    field.push_back(in.get<T>());
  });
}

}  // namespace

SphereExchange::SphereExchange(Decomposition decomposition, double reach) : d_(std::move(decomposition)), reach_(reach) {}

void SphereExchange::migrate(ParticleStore& p, ContactRecords& records) const {
  // Rounds of one step along each axis towards the owner, until every sphere
  // is home: one round after a neighbour rebuild (spheres move less than a
  // box), more after a load balance moved the cut planes far.
  for (int round = 0;; ++round) {
    bool misplaced = false;
    for (std::size_t i = 0; i < p.owned() && !misplaced; ++i) misplaced = !d_.grid.owns(p.position[i]);
    if (!d_.comm.any(misplaced)) return;
    if (round > 3 * (d_.grid.counts()[0] + d_.grid.counts()[1] + d_.grid.counts()[2]))
      throw std::logic_error("SphereExchange::migrate: spheres do not reach their owners");
    migrate_one_box(p, records);
  }
}

void SphereExchange::migrate_one_box(ParticleStore& p, ContactRecords& records) const {
  const auto& grid = d_.grid;
  if (p.size() != p.owned()) throw std::logic_error("SphereExchange::migrate with halo copies in the store");
  for (int axis = 0; axis < 3; ++axis) {
    const int n_axis = grid.counts()[axis];
    if (n_axis == 1) continue;
    for (int side : {-1, 1}) {
      const int to = grid.neighbour(axis, side), from = grid.neighbour(axis, -side);
      // Spheres whose owner lies on this side along this axis.
      std::vector<std::uint8_t> keep(p.owned(), 1);
      std::vector<std::int64_t> leaving;
      ByteWriter out;
      std::uint64_t count = 0;
      for (std::size_t i = 0; i < p.owned(); ++i) {
        const double x = axis == 0 ? p.position[i].x : axis == 1 ? p.position[i].y : p.position[i].z;
        const int cell = grid.cell_of(x, axis);
        if (to < 0 || grid.direction_to(cell, axis) != side) continue;
        keep[i] = 0;
        leaving.push_back(p.id[i]);
        ++count;
      }
      out.put(count);
      for (std::size_t i = 0; i < p.owned(); ++i)
        if (!keep[i]) pack_sphere(p, i, out);
      // Their contact records (those of a pair with a staying sphere stay too).
      std::sort(leaving.begin(), leaving.end());
      const auto gone = [&](std::int64_t id) { return std::binary_search(leaving.begin(), leaving.end(), id); };
      ContactRecords theirs;
      for (const auto& r : records.pairs)
        if (gone(r.low) || gone(r.high)) theirs.pairs.push_back(r);
      for (const auto& r : records.walls)
        if (gone(r.sphere)) theirs.walls.push_back(r);
      write_records(theirs, out);
      const std::vector<char> in_bytes = d_.comm.exchange(to, out.take(), from);
      p.keep_owned(keep);
      if (in_bytes.empty()) continue;
      ByteReader in(in_bytes);
      const auto arrivals = in.get<std::uint64_t>();
      for (std::uint64_t k = 0; k < arrivals; ++k) unpack_sphere(p, in);
      p.set_owned(p.size());
      read_records(in, records);
      records.sort_unique();
    }
  }
}

void SphereExchange::build_halo(ParticleStore& p) {
  p.drop_halo();
  swaps_ = parallel::build_halo_swaps(
      d_.comm, d_.grid, reach_, p.position, [&](std::uint32_t i, ByteWriter& out) { pack_sphere(p, i, out); },
      [&](ByteReader& in) { unpack_sphere(p, in); });
  // Halo copies are not integrated: no force of their own.
  for (std::size_t i = p.owned(); i < p.size(); ++i) p.force[i] = p.torque[i] = p.external_force[i] = Vec3{};
}

void SphereExchange::update_halo(ParticleStore& p) const {
  parallel::update_halo_swaps(d_.comm, swaps_, out_, in_, p.position, p.velocity, p.angular_velocity);
}

void write_records(const ContactRecords& records, ByteWriter& out) {
  out.put(static_cast<std::uint64_t>(records.pairs.size()));
  for (const auto& r : records.pairs) out.put(r);
  out.put(static_cast<std::uint64_t>(records.walls.size()));
  for (const auto& r : records.walls) out.put(r);
}

void read_records(ByteReader& in, ContactRecords& records) {
  const auto pairs = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < pairs; ++k) records.pairs.push_back(in.get<PairRecord>());
  const auto walls = in.get<std::uint64_t>();
  for (std::uint64_t k = 0; k < walls; ++k) records.walls.push_back(in.get<WallRecord>());
}

ParticleStore gather_by_id(const ParticleStore& local, const parallel::Communicator& comm) {
  ParticleStore& source = const_cast<ParticleStore&>(local);  // read only: pack_sphere reads
  ByteWriter out;
  out.put(static_cast<std::uint64_t>(local.owned()));
  for (std::size_t i = 0; i < local.owned(); ++i) pack_sphere(source, i, out);
  const auto parts = comm.gather(out.take());
  ParticleStore all;
  for (const auto& bytes : parts) {
    ByteReader in(bytes);
    const auto n = in.get<std::uint64_t>();
    for (std::uint64_t k = 0; k < n; ++k) unpack_sphere(all, in);
  }
  all.set_owned(all.size());
  std::vector<std::uint32_t> order(all.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return all.id[a] < all.id[b]; });
  all.permute(order);
  return all;
}

std::uint64_t sphere_state_digest(const ParticleStore& s) {
  std::uint64_t h = 1469598103934665603ull;
  const auto add = [&h](const void* data, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ c[k]) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < s.owned(); ++i) {
    add(&s.id[i], sizeof s.id[i]);
    for (const Vec3* v : {&s.position[i], &s.velocity[i], &s.angular_velocity[i], &s.force[i], &s.torque[i]})
      add(v, sizeof *v);
  }
  return h;
}

}  // namespace laden::dem
