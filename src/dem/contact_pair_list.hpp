// The DEM's contact pair list: a Verlet list with a skin, built on the shared
// spatial::CellList. It holds each candidate pair once (half list, j > i) with
// its contact history (tangential displacement) and per-pair force output, so
// the force loop runs over pairs without races and a per-particle gather sums
// the results in a fixed order: results are bit-identical for any thread count.
//
// Rebuilt when any sphere may have moved more than half the skin since the
// last build (LAMMPS-style criterion, bounded by the sum over steps of the
// largest speed times dt, which needs no stored positions). A rebuild can also sort the spheres by cell for memory
// locality; contact histories follow their pairs through the reordering.
#pragma once
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "cell_list.hpp"
#include "particle_store.hpp"

namespace laden::dem {

// The tangential (and "epsd" rolling) histories of the contacts, keyed by the
// spheres' ids instead of their indices: what a decomposed run carries over a
// rebuild, when spheres change rank and halo copies change index. Pair
// histories are oriented from the lower id to the higher. Only non-zero
// histories are kept (a zero one is what a new contact starts from).
struct PairRecord {
  std::int64_t low = 0, high = 0;
  Vec3 history, rolling;
};
struct WallRecord {
  std::int64_t sphere = 0;
  std::uint32_t wall = 0;
  std::uint32_t unused = 0;  // named padding: the bytes a checkpoint and a message carry are all set
  Vec3 history, rolling;
};
struct ContactRecords {
  std::vector<PairRecord> pairs;
  std::vector<WallRecord> walls;
  // Sorted by key, one record per key (copies from two ranks are equal).
  void sort_unique();
  const PairRecord* find(std::int64_t low, std::int64_t high) const;
  const WallRecord* find_wall(std::int64_t sphere, std::uint32_t wall) const;
};

class ContactPairList {
 public:
  ContactPairList(const Domain& domain, double skin) : domain_(domain), skin_(skin) {}

  // Rebuilds the list from the current positions. With sort, the particle
  // store is reordered by cell first; new_to_old()/old_to_new() then describe
  // the permutation (identity otherwise). Throws InputError when a periodic
  // axis is shorter than two cutoffs.
  void rebuild(ParticleStore& particles, bool sort);
  // The same for a decomposed run: the store holds owned spheres and halo
  // copies; pairs are those with an owned first partner (halo-halo pairs
  // belong to other ranks), and the histories come from `carry` (sorted).
  void rebuild_distributed(ParticleStore& particles, const ContactRecords& carry);
  // The non-zero histories of the current list by id (pairs whose lower-index
  // partner is owned, walls of owned spheres).
  ContactRecords records(const ParticleStore& particles) const;

  double skin() const { return skin_; }
  std::size_t pair_count() const { return partner_.size(); }
  std::size_t rebuild_count() const { return rebuilds_; }
  std::span<const std::uint32_t> new_to_old() const { return new_to_old_; }
  std::span<const std::uint32_t> old_to_new() const { return old_to_new_; }

  // Half list in CSR form: pairs of i are [start[i], start[i+1]), partner j > i.
  std::span<const std::uint32_t> start() const { return start_; }
  std::span<const std::uint32_t> partner() const { return partner_; }
  std::vector<Vec3>& history() { return history_; }
  std::vector<Vec3>& pair_force() { return pair_force_; }
  std::vector<Vec3>& pair_n_cross_ft() { return pair_n_cross_ft_; }
  std::vector<std::uint8_t>& touching() { return touching_; }
  const std::vector<Vec3>& history() const { return history_; }
  const std::vector<Vec3>& pair_force() const { return pair_force_; }
  const std::vector<Vec3>& pair_n_cross_ft() const { return pair_n_cross_ft_; }
  const std::vector<std::uint8_t>& touching() const { return touching_; }
  // Per-particle gather: particle i is the first of the pairs
  // [start[i], start[i+1]) and the partner of the pairs reverse_pair[r] for r
  // in [reverse_start[i], reverse_start[i+1]), in increasing pair order.
  std::span<const std::uint32_t> reverse_start() const { return reverse_start_; }
  std::span<const std::uint32_t> reverse_pair() const { return reverse_pair_; }
  // The same gather as one list: sphere i's pairs are contact_code[r] for r in
  // [contact_start[i], contact_start[i+1]), code = 2 k + 1 when i is the second
  // partner of pair k, 2 k when the first; first-partner pairs come first.
  std::span<const std::uint32_t> contact_start() const { return contact_start_; }
  std::span<const std::uint32_t> contact_code() const { return contact_code_; }
  // First partner of each pair, and sphere of each wall candidate (flat loops).
  std::span<const std::uint32_t> pair_owner() const { return pair_owner_; }
  std::span<const std::uint32_t> wall_owner() const { return wall_owner_; }
  // Bound on the distance any sphere moved since the last build.
  void add_travel(double distance) { travelled_ += distance; }
  double travelled() const { return travelled_; }
  void set_travelled(double distance) { travelled_ = distance; }
  bool needs_rebuild() const { return travelled_ > 0.5 * skin_; }

  // A second history per contact, the "epsd" rolling spring (the torque on
  // the first partner, rolling_spring_dashpot.hpp), carried over rebuilds
  // and reorderings as the tangential one (negated when the partners swap).
  // Off by default: then empty and not in the state.
  void keep_rolling_history(bool on) { keep_rolling_ = on; }
  std::vector<Vec3>& rolling_history() { return rolling_history_; }
  std::vector<Vec3>& wall_rolling_history() { return wall_rolling_history_; }
  Vec3 rolling_history_of(std::uint32_t a, std::uint32_t b) const;

  // Tangential history of the pair (a, b) by particle index, zero if absent.
  Vec3 history_of(std::uint32_t a, std::uint32_t b) const;

  // Sphere-wall candidates (free spheres within R + skin of a wall plane), in
  // CSR form by sphere: [wall_start[i], wall_start[i+1]), each with its wall
  // index, tangential history and force output.
  std::span<const std::uint32_t> wall_start() const { return wall_start_; }
  std::span<const std::uint32_t> wall_index() const { return wall_index_; }
  std::vector<Vec3>& wall_history() { return wall_history_; }
  std::vector<Vec3>& wall_force() { return wall_force_; }
  std::vector<Vec3>& wall_n_cross_ft() { return wall_n_cross_ft_; }
  std::vector<std::uint8_t>& wall_touching() { return wall_touching_; }
  const std::vector<std::uint8_t>& wall_touching() const { return wall_touching_; }
  const std::vector<Vec3>& wall_force() const { return wall_force_; }
  const std::vector<Vec3>& wall_n_cross_ft() const { return wall_n_cross_ft_; }
  Vec3 wall_history_of(std::uint32_t i, std::uint32_t wall) const;

  template <class Visitor> void visit_state(Visitor&& v) {
    v(start_); v(partner_); v(history_); v(pair_force_); v(pair_n_cross_ft_); v(touching_);
    v(reverse_start_); v(reverse_pair_); v(travelled_); v(rebuilds_);
    v(wall_start_); v(wall_index_); v(wall_history_); v(wall_force_); v(wall_n_cross_ft_); v(wall_touching_);
    if (keep_rolling_) { v(rolling_history_); v(wall_rolling_history_); }
    require_consistent_shape();  // a checkpoint's lists are read in through here
  }
  // contact_start/code and the owners, from the CSR lists (after a rebuild,
  // and by the solver after a restart load); each sphere's contacts in the
  // order of their partners' ids (ids: of every row's sphere), so its force
  // sums in an order that depends neither on indices nor on who owns whom.
  void build_derived(std::span<const std::int64_t> ids);
  // InputError naming the first inconsistency of the lists (a restart's
  // checkpoint read in): CSR offsets, partner and wall indices in range, one
  // history entry per candidate; particles: the store's size.
  void require_consistent(std::size_t particles) const;
  void require_consistent_shape() const;  // the same without the sphere count

 private:
  void build_pairs(ParticleStore& p, bool sort, const ContactRecords* carry);
  void build_reverse(std::size_t n);
  void build_wall_candidates(const ParticleStore& p, const ContactRecords* carry);
  std::vector<std::pair<std::int64_t, std::uint32_t>> order_scratch_;

  Domain domain_;
  double skin_;
  std::optional<CellList> cells_;
  double cell_cutoff_ = 0.0;
  std::size_t rebuilds_ = 0;
  std::vector<std::uint32_t> start_, partner_;
  std::vector<Vec3> history_, pair_force_, pair_n_cross_ft_;
  std::vector<std::uint8_t> touching_;
  std::vector<std::uint32_t> reverse_start_, reverse_pair_;
  std::vector<std::uint32_t> contact_start_, contact_code_, pair_owner_, wall_owner_;
  double travelled_ = 0.0;
  std::vector<std::uint32_t> wall_start_, wall_index_;
  std::vector<Vec3> wall_history_, wall_force_, wall_n_cross_ft_;
  std::vector<std::uint8_t> wall_touching_;
  bool keep_rolling_ = false;
  std::vector<Vec3> rolling_history_, wall_rolling_history_;
  // Work arrays kept between rebuilds.
  std::vector<std::uint32_t> new_to_old_, old_to_new_, old_start_, old_partner_, counts_;
  std::vector<Vec3> old_history_;
  std::vector<std::uint32_t> old_wall_start_, old_wall_index_;
  std::vector<Vec3> old_wall_history_;
  std::vector<Vec3> old_rolling_history_, old_wall_rolling_history_;
};

}  // namespace laden::dem
