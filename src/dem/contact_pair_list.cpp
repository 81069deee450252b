#include "contact_pair_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "errors.hpp"
#include "parallel_chunks.hpp"

namespace laden::dem {

namespace {

bool may_touch(const ParticleStore& p, std::uint32_t a, std::uint32_t b) {
  if (p.fixed[a] && p.fixed[b]) return false;
  return p.clump[a] == no_clump || p.clump[a] != p.clump[b];
}

// Cells at least `cutoff` wide and no more than about 64 per sphere (plus
// 4096): a few spheres in a large domain (one grain settling in a column)
// would otherwise be binned into up to 2^30 empty cells at every rebuild.
// Dense beds lie far below the cap, so their cells are the cutoff's.
double cell_size(const Domain& domain, double cutoff, std::size_t spheres) {
  double measure = 1.0, shortest_periodic_half = INFINITY;
  for (int a = 0; a < domain.dimension; ++a) {
    const double length = domain.hi[a] - domain.lo[a];
    measure *= length;
    if (domain.periodic[a]) shortest_periodic_half = std::min(shortest_periodic_half, 0.5 * length);
  }
  const double sparse = std::pow(measure / (64.0 * static_cast<double>(spheres) + 4096.0), 1.0 / domain.dimension);
  return std::max(cutoff, std::min(sparse, shortest_periodic_half));
}

}  // namespace

void ContactPairList::rebuild(ParticleStore& p, bool sort) { build_pairs(p, sort, nullptr); }

void ContactPairList::rebuild_distributed(ParticleStore& p, const ContactRecords& carry) {
  build_pairs(p, false, &carry);
}

void ContactPairList::build_pairs(ParticleStore& p, bool sort, const ContactRecords* carry) {
  const std::size_t n = p.size();
  const std::size_t rows_with_pairs = carry ? p.owned() : n;  // halo-halo pairs belong to other ranks
  double max_radius = 0.0;
  for (std::size_t i = 0; i < n; ++i) max_radius = std::max(max_radius, p.radius[i]);
  const double cutoff = std::max(2.0 * max_radius + skin_, 1e-300);
  const double cell = cell_size(domain_, cutoff, n);
  if (!cells_ || cell != cell_cutoff_) {
    cells_.emplace(domain_, cell);
    cell_cutoff_ = cell;
  }
  cells_->build(p.position);

  new_to_old_.resize(n);
  old_to_new_.resize(n);
  if (sort && p.owned() == n) {
    const auto order = cells_->order();
    std::copy(order.begin(), order.end(), new_to_old_.begin());
  } else {
    std::iota(new_to_old_.begin(), new_to_old_.end(), 0u);
  }
  for (std::size_t i = 0; i < n; ++i) old_to_new_[new_to_old_[i]] = static_cast<std::uint32_t>(i);

  // Keep the previous list (in the indices before this rebuild) for the histories.
  std::swap(old_start_, start_);
  std::swap(old_partner_, partner_);
  std::swap(old_history_, history_);
  std::swap(old_rolling_history_, rolling_history_);
  // Spheres appended since (pouring) have no history; the others keep their old indices.
  const std::size_t old_n = old_start_.empty() ? 0 : old_start_.size() - 1;
  const bool had_list = !carry && old_n > 0 && old_n <= n;

  // Two passes over the cell list, in the new order: count, then fill.
  const auto ns = static_cast<std::ptrdiff_t>(n);
  counts_.assign(n + 1, 0);
  const CellList& cells = *cells_;
  const double skin = skin_;
  auto visit_pairs = [&](std::uint32_t i, auto&& emit) {
    const std::uint32_t oi = new_to_old_[i];
    const Vec3 xi = p.position[oi];
    const double ri = p.radius[oi];
    cells.for_each_near(xi, cutoff, [&](std::uint32_t oj, const Vec3&, double r2) {
      const std::uint32_t j = old_to_new_[oj];
      if (j <= i || !may_touch(p, oi, oj)) return;
      const double reach = ri + p.radius[oj] + skin;
      if (r2 < reach * reach) emit(j);
    });
  };
  for_chunks(ns, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
    for (std::ptrdiff_t is = begin; is < end; ++is) {
      std::uint32_t c = 0;
      if (static_cast<std::size_t>(is) < rows_with_pairs) visit_pairs(static_cast<std::uint32_t>(is), [&](std::uint32_t) { ++c; });
      counts_[is + 1] = c;
    }
  });
  start_.resize(n + 1);
  start_[0] = 0;
  for (std::size_t i = 0; i < n; ++i) start_[i + 1] = start_[i] + counts_[i + 1];
  const std::size_t pairs = start_[n];
  partner_.resize(pairs);
  history_.assign(pairs, Vec3{});
  pair_force_.assign(pairs, Vec3{});
  pair_n_cross_ft_.assign(pairs, Vec3{});
  touching_.assign(pairs, 0);
  rolling_history_.assign(keep_rolling_ ? pairs : 0, Vec3{});
  const bool had_rolling = keep_rolling_ && old_rolling_history_.size() == old_history_.size();
  for_chunks(ns, [&](std::ptrdiff_t begin, std::ptrdiff_t end) {
  for (std::ptrdiff_t is = begin; is < end; ++is) {
    const auto i = static_cast<std::uint32_t>(is);
    std::uint32_t k = start_[i];
    if (i >= rows_with_pairs) continue;
    visit_pairs(i, [&](std::uint32_t j) { partner_[k++] = j; });
    std::sort(partner_.begin() + start_[i], partner_.begin() + start_[i + 1]);
    if (carry) {  // by id (no sort: the indices are the store's)
      for (std::uint32_t m = start_[i]; m < start_[i + 1]; ++m) {
        const std::int64_t a = p.id[i], b = p.id[partner_[m]];
        const PairRecord* r = carry->find(std::min(a, b), std::max(a, b));
        if (!r) continue;
        history_[m] = a < b ? r->history : -r->history;
        touching_[m] = r->history == Vec3{} ? 0 : 1;
        if (keep_rolling_) rolling_history_[m] = a < b ? r->rolling : -r->rolling;
      }
      continue;
    }
    if (!had_list) continue;
    // Carry the tangential histories over: the pair was stored under the smaller old index.
    for (std::uint32_t m = start_[i]; m < start_[i + 1]; ++m) {
      const std::uint32_t oi = new_to_old_[i], oj = new_to_old_[partner_[m]];
      const std::uint32_t a = std::min(oi, oj), b = std::max(oi, oj);
      if (a >= old_n) continue;
      const auto first = old_partner_.begin() + old_start_[a], last = old_partner_.begin() + old_start_[a + 1];
      const auto found = std::lower_bound(first, last, b);
      if (found != last && *found == b) {
        const auto old_k = static_cast<std::size_t>(found - old_partner_.begin());
        const Vec3& h = old_history_[old_k];
        history_[m] = oi < oj ? h : -h;
        touching_[m] = h == Vec3{} ? 0 : 1;
        if (had_rolling) rolling_history_[m] = oi < oj ? old_rolling_history_[old_k] : -old_rolling_history_[old_k];
      }
    }
  }
  });
  build_wall_candidates(p, carry);
  if (new_to_old_.size() == n && sort && p.owned() == n) p.permute(new_to_old_);
  travelled_ = 0.0;
  build_reverse(n);
  build_derived(p.id);
  ++rebuilds_;
}

namespace {

// Offsets of a CSR list over n rows: n + 1 of them, from 0, not decreasing, to entries.
bool valid_offsets(const std::vector<std::uint32_t>& start, std::size_t n, std::size_t entries) {
  if (start.size() != n + 1 || start.front() != 0 || start.back() != entries) return false;
  return std::is_sorted(start.begin(), start.end());
}

bool all_below(const std::vector<std::uint32_t>& v, std::size_t limit) {
  return std::all_of(v.begin(), v.end(), [limit](std::uint32_t x) { return x < limit; });
}

}  // namespace

void ContactPairList::require_consistent(std::size_t particles) const {
  const std::size_t rows = start_.empty() ? 0 : start_.size() - 1;
  if (rows != particles && !start_.empty())
    throw InputError(fmt::format("checkpoint: the DEM contact list is inconsistent ({} rows for {} spheres); "
                                 "expected a checkpoint this program wrote",
                                 rows, particles));
  require_consistent_shape();
}

void ContactPairList::require_consistent_shape() const {
  const auto fail = [](const std::string& what) {
    throw InputError("checkpoint: the DEM contact list is inconsistent (" + what +
                     "); expected a checkpoint this program wrote");
  };
  if (start_.empty()) {
    if (!partner_.empty() || !wall_index_.empty()) fail("entries without offsets");
    return;
  }
  const std::size_t n = start_.size() - 1, pairs = partner_.size(), walls = wall_index_.size();
  if (!valid_offsets(start_, n, pairs)) fail("pair offsets");
  if (!all_below(partner_, n)) fail("a partner beyond the spheres");
  if (history_.size() != pairs || pair_force_.size() != pairs || pair_n_cross_ft_.size() != pairs ||
      touching_.size() != pairs)
    fail("pair histories of another length than the pairs");
  if (!valid_offsets(reverse_start_, n, reverse_pair_.size()) || reverse_pair_.size() != pairs ||
      !all_below(reverse_pair_, pairs))
    fail("reverse pair list");
  if (!valid_offsets(wall_start_, n, walls)) fail("wall offsets");
  if (!all_below(wall_index_, domain_.walls.size())) fail("a wall index beyond the walls");
  if (wall_history_.size() != walls || wall_force_.size() != walls || wall_n_cross_ft_.size() != walls ||
      wall_touching_.size() != walls)
    fail("wall histories of another length than the wall contacts");
  if (keep_rolling_ && (rolling_history_.size() != pairs || wall_rolling_history_.size() != walls))
    fail("rolling histories of another length than the contacts");
}

void ContactPairList::build_derived(std::span<const std::int64_t> ids) {
  const std::size_t n = start_.empty() ? 0 : start_.size() - 1;
  if (reverse_start_.size() != n + 1 || wall_start_.size() != n + 1 || ids.size() < n) return;  // no list yet
  pair_owner_.resize(partner_.size());
  wall_owner_.resize(wall_index_.size());
  contact_start_.resize(n + 1);
  contact_code_.resize(2 * partner_.size());
  contact_start_[0] = 0;
  std::uint32_t r = 0;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) pair_owner_[k] = i;
  for (std::uint32_t i = 0; i < n; ++i) {
    auto& order = order_scratch_;
    order.clear();
    for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) order.emplace_back(ids[partner_[k]], 2 * k);
    for (std::uint32_t q = reverse_start_[i]; q < reverse_start_[i + 1]; ++q) {
      const std::uint32_t k = reverse_pair_[q];
      if (pair_owner_[k] < n) order.emplace_back(ids[pair_owner_[k]], 2 * k + 1);
    }
    std::sort(order.begin(), order.end());
    for (const auto& entry : order) contact_code_[r++] = entry.second;
    contact_start_[i + 1] = r;
    for (std::uint32_t c = wall_start_[i]; c < wall_start_[i + 1]; ++c) wall_owner_[c] = i;
  }
}

namespace {

// -0 as +0: the two owners of a border pair hold its history negated, so a
// zero component may carry either sign; the record (and a digest over it)
// must not depend on whose copy it is. Adding +0 changes nothing else.
Vec3 without_negative_zero(const Vec3& v) { return Vec3{v.x + 0.0, v.y + 0.0, v.z + 0.0}; }

}  // namespace

ContactRecords ContactPairList::records(const ParticleStore& p) const {
  ContactRecords out;
  const std::size_t n = start_.empty() ? 0 : start_.size() - 1;
  if (n > p.size()) return out;
  for (std::uint32_t i = 0; i < n; ++i) {
    for (std::uint32_t k = start_[i]; k < start_[i + 1]; ++k) {
      const bool rolling = keep_rolling_ && rolling_history_[k] != Vec3{};
      if (history_[k] == Vec3{} && !rolling) continue;
      const std::int64_t a = p.id[i], b = p.id[partner_[k]];
      const Vec3 h = a < b ? history_[k] : -history_[k];
      const Vec3 s = keep_rolling_ ? (a < b ? rolling_history_[k] : -rolling_history_[k]) : Vec3{};
      out.pairs.push_back({std::min(a, b), std::max(a, b), without_negative_zero(h), without_negative_zero(s)});
    }
    if (i >= p.owned()) continue;
    for (std::uint32_t c = wall_start_[i]; c < wall_start_[i + 1]; ++c) {
      const Vec3 s = keep_rolling_ ? wall_rolling_history_[c] : Vec3{};
      if (wall_history_[c] == Vec3{} && s == Vec3{}) continue;
      out.walls.push_back({p.id[i], wall_index_[c], 0, without_negative_zero(wall_history_[c]), without_negative_zero(s)});
    }
  }
  out.sort_unique();
  return out;
}

void ContactRecords::sort_unique() {
  const auto pair_key = [](const PairRecord& r) { return std::pair(r.low, r.high); };
  std::stable_sort(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) { return pair_key(a) < pair_key(b); });
  pairs.erase(std::unique(pairs.begin(), pairs.end(), [&](const auto& a, const auto& b) { return pair_key(a) == pair_key(b); }),
              pairs.end());
  const auto wall_key = [](const WallRecord& r) { return std::pair(r.sphere, r.wall); };
  std::stable_sort(walls.begin(), walls.end(), [&](const auto& a, const auto& b) { return wall_key(a) < wall_key(b); });
  walls.erase(std::unique(walls.begin(), walls.end(), [&](const auto& a, const auto& b) { return wall_key(a) == wall_key(b); }),
              walls.end());
}

const PairRecord* ContactRecords::find(std::int64_t low, std::int64_t high) const {
  const auto it = std::lower_bound(pairs.begin(), pairs.end(), std::pair(low, high),
                                   [](const PairRecord& r, const std::pair<std::int64_t, std::int64_t>& key) {
                                     return std::pair(r.low, r.high) < key;
                                   });
  return it != pairs.end() && it->low == low && it->high == high ? &*it : nullptr;
}

const WallRecord* ContactRecords::find_wall(std::int64_t sphere, std::uint32_t wall) const {
  const auto it = std::lower_bound(walls.begin(), walls.end(), std::pair(sphere, wall),
                                   [](const WallRecord& r, const std::pair<std::int64_t, std::uint32_t>& key) {
                                     return std::pair(r.sphere, r.wall) < key;
                                   });
  return it != walls.end() && it->sphere == sphere && it->wall == wall ? &*it : nullptr;
}

// Runs before the store is permuted: reads particle oi = new_to_old[i].
void ContactPairList::build_wall_candidates(const ParticleStore& p, const ContactRecords* carry) {
  const std::size_t n = new_to_old_.size();
  std::swap(old_wall_start_, wall_start_);
  std::swap(old_wall_index_, wall_index_);
  std::swap(old_wall_history_, wall_history_);
  std::swap(old_wall_rolling_history_, wall_rolling_history_);
  const bool had_rolling = keep_rolling_ && old_wall_rolling_history_.size() == old_wall_history_.size();
  const std::size_t old_n = old_wall_start_.empty() ? 0 : old_wall_start_.size() - 1;
  const bool had_list = !carry && old_n > 0 && old_n <= n;  // spheres appended since (pouring) have no history
  const std::size_t rows_with_walls = carry ? p.owned() : n;
  wall_start_.assign(n + 1, 0);
  wall_index_.clear();
  wall_history_.clear();
  wall_rolling_history_.clear();
  const auto& walls = domain_.walls;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t oi = new_to_old_[i];
    if (!p.fixed[oi] && i < rows_with_walls)
      for (std::uint32_t w = 0; w < walls.size(); ++w) {
        if (walls[w].signed_distance(p.position[oi]) >= p.radius[oi] + skin_) continue;
        Vec3 h, spring;
        if (carry)
          if (const WallRecord* r = carry->find_wall(p.id[oi], w)) h = r->history, spring = r->rolling;
        if (had_list && oi < old_n)
          for (std::uint32_t c = old_wall_start_[oi]; c < old_wall_start_[oi + 1]; ++c)
            if (old_wall_index_[c] == w) {
              h = old_wall_history_[c];
              if (had_rolling) spring = old_wall_rolling_history_[c];
            }
        wall_index_.push_back(w);
        wall_history_.push_back(h);
        if (keep_rolling_) wall_rolling_history_.push_back(spring);
      }
    wall_start_[i + 1] = static_cast<std::uint32_t>(wall_index_.size());
  }
  const std::size_t candidates = wall_index_.size();
  wall_force_.assign(candidates, Vec3{});
  wall_n_cross_ft_.assign(candidates, Vec3{});
  wall_touching_.assign(candidates, 0);
  for (std::size_t c = 0; c < candidates; ++c) wall_touching_[c] = wall_history_[c] == Vec3{} ? 0 : 1;
}

Vec3 ContactPairList::wall_history_of(std::uint32_t i, std::uint32_t wall) const {
  if (i + 1 >= wall_start_.size()) return {};
  for (std::uint32_t c = wall_start_[i]; c < wall_start_[i + 1]; ++c)
    if (wall_index_[c] == wall) return wall_history_[c];
  return {};
}

void ContactPairList::build_reverse(std::size_t n) {
  reverse_start_.assign(n + 1, 0);
  for (std::uint32_t j : partner_) ++reverse_start_[j + 1];
  for (std::size_t i = 0; i < n; ++i) reverse_start_[i + 1] += reverse_start_[i];
  reverse_pair_.resize(partner_.size());
  counts_.assign(reverse_start_.begin(), reverse_start_.end() - 1);
  for (std::uint32_t k = 0; k < partner_.size(); ++k) reverse_pair_[counts_[partner_[k]]++] = k;
}

Vec3 ContactPairList::rolling_history_of(std::uint32_t a, std::uint32_t b) const {
  const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
  if (!keep_rolling_ || lo + 1 >= start_.size()) return {};
  for (std::uint32_t k = start_[lo]; k < start_[lo + 1]; ++k)
    if (partner_[k] == hi) return a < b ? rolling_history_[k] : -rolling_history_[k];
  return {};
}

Vec3 ContactPairList::history_of(std::uint32_t a, std::uint32_t b) const {
  const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
  if (lo + 1 >= start_.size()) return {};
  for (std::uint32_t k = start_[lo]; k < start_[lo + 1]; ++k)
    if (partner_[k] == hi) return a < b ? history_[k] : -history_[k];
  return {};
}

}  // namespace laden::dem
