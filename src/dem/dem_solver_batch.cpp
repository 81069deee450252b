// Batched stepping of DemSolver for spheres without clumps: a run of steps in
// one OpenMP region with two barriers per step,
//   [pair forces of my spheres] | [gather, closing half kick, next opening half
//   kick and drift of my spheres] |
// then every thread reads the per-thread flags and takes the same decision
// (go on, stop for a neighbour rebuild, stop on a numerical failure). In a
// decomposed run (sphere_exchange.hpp) thread 0 then agrees the flags with
// the other ranks (one allreduce) and, going on, sends the halo's new
// positions, each between two barriers (MPI_THREAD_FUNNELED). The
// arithmetic per sphere is that of the per-step path (same kernels, same
// order), so the results do not depend on how steps are grouped into calls nor
// on the thread count.
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dem_solver.hpp"
#include "drag_kick.hpp"
#include "gravity_ramp.hpp"
#include "parallel_chunks.hpp"
#include "spin_barrier.hpp"
#include "step_kernels.hpp"

namespace laden::dem {

namespace {

// One cache line per thread for what the barrier publishes.
struct alignas(64) ThreadFlags {
  double max_speed2 = 0.0;
  int bad = 0;  // 1: a sphere outside the domain or non-finite, 2: too many contacts
};

enum class Stop { done, rebuild, position, contacts };

// Velocity-Verlet updates of free spheres (no clumps), with every loop
// constant held by value; the loops work on a local copy so stores through the
// state pointers cannot alias the constants.
struct FreeSphereUpdate {
  Vec3* x;
  Vec3* v;
  Vec3* w;
  Vec3* force;
  Vec3* torque;
  const double* inverse_mass;
  const double* inverse_moment;
  const std::uint8_t* fixed;
  const double* drag_k;  // K_i of the implicit drag (ParticleStore::drag_coefficient), nullptr without
  const Vec3* drag_u;
  PeriodicBox box;
  double dt, half;
  std::size_t max_contacts;

  FreeSphereUpdate(ParticleStore& p, const PeriodicBox& b, double dt_, std::size_t max_contacts_)
      : x(p.position.data()), v(p.velocity.data()), w(p.angular_velocity.data()), force(p.force.data()),
        torque(p.torque.data()), inverse_mass(p.inverse_mass.data()),
        inverse_moment(p.inverse_moment_of_inertia.data()), fixed(p.fixed.data()),
        drag_k(p.drag_coefficient.empty() ? nullptr : p.drag_coefficient.data()),
        drag_u(p.drag_velocity.empty() ? nullptr : p.drag_velocity.data()), box(b), dt(dt_), half(0.5 * dt_),
        max_contacts(max_contacts_) {}

  // A half kick of v by f, with the implicit drag when there is one.
  [[gnu::always_inline]] Vec3 kick(std::size_t i, const Vec3& vi, const Vec3& fi) const {
    if (drag_k) return drag_kick(vi, fi, drag_k[i], drag_u[i], half, inverse_mass[i]);
    return fi * (half * inverse_mass[i]);
  }

  // Opening half kick and drift of sphere i.
  [[gnu::always_inline]] void open(std::size_t i, ThreadFlags& f) const {
    if (!fixed[i]) {
      v[i] += kick(i, v[i], force[i]);
      w[i] += torque[i] * (half * inverse_moment[i]);
      Vec3 xn = x[i] + v[i] * dt;
      if (box.any_periodic) xn = box.wrap(xn);
      x[i] = xn;
    }
    if (!box.inside(x[i])) f.bad |= 1;  // also catches NaN
    f.max_speed2 = std::max(f.max_speed2, norm2(v[i]));
  }

  [[gnu::noinline]] ThreadFlags open_all(std::size_t begin, std::size_t end) const {
    const FreeSphereUpdate local = *this;
    ThreadFlags f;
    for (std::size_t i = begin; i < end; ++i) local.open(i, f);
    return f;
  }

  // Gather, closing half kick and, with next, the next step's opening kick and drift.
  [[gnu::noinline]] ThreadFlags close_and_open(const GatherKernel& gather, std::size_t begin, std::size_t end,
                                               bool next) const {
    const FreeSphereUpdate local = *this;
    const GatherKernel g = gather;
    ThreadFlags f;
    // One pass over the spheres: sphere i's next opening kick needs only its
    // own new force, so it follows its closing kick at once (same operations
    // as a separate open pass, one read of the sphere's state less).
    if (next)
      for (std::size_t i = begin; i < end; ++i) local.close_open(g, i, f);
    else
      for (std::size_t i = begin; i < end; ++i) local.close(g, i, f);
    return f;
  }

  [[gnu::always_inline]] void close(const GatherKernel& g, std::size_t i, ThreadFlags& f) const {
    Vec3 fi, ti;
    if (!g(i, fi, ti)) f.bad |= 2;
    force[i] = fi;
    torque[i] = ti;
    if (!fixed[i]) {  // closing half kick
      v[i] += kick(i, v[i], fi);
      w[i] += ti * (half * inverse_moment[i]);
    }
  }

  // close(), then open() with the force and torque still in registers.
  [[gnu::always_inline]] void close_open(const GatherKernel& g, std::size_t i, ThreadFlags& f) const {
    Vec3 fi, ti;
    if (!g(i, fi, ti)) f.bad |= 2;
    force[i] = fi;
    torque[i] = ti;
    Vec3 vi = v[i];
    if (!fixed[i]) {
      const Vec3 wi = w[i];
      const double kick_v = half * inverse_mass[i], kick_w = half * inverse_moment[i];
      if (drag_k) {
        vi += drag_kick(vi, fi, drag_k[i], drag_u[i], half, inverse_mass[i]);  // closing half kick
        vi += drag_kick(vi, fi, drag_k[i], drag_u[i], half, inverse_mass[i]);  // next opening half kick
      } else {
        vi += fi * kick_v;  // closing half kick
        vi += fi * kick_v;  // next opening half kick
      }
      w[i] = (wi + ti * kick_w) + ti * kick_w;
      v[i] = vi;
      Vec3 xn = x[i] + vi * dt;
      if (box.any_periodic) xn = box.wrap(xn);
      x[i] = xn;
    }
    if (!box.inside(x[i])) f.bad |= 1;  // also catches NaN
    f.max_speed2 = std::max(f.max_speed2, norm2(vi));
  }
};

}  // namespace

void DemSolver::advance_free(int count, double dt, bool land, double final_end) {
  if (!(dt > 0.0)) throw std::invalid_argument("DemSolver: a step must move time forward");
  ParticleStore& p = particles_;
  // The owned spheres: in a decomposed run a rebuild moves spheres between
  // ranks, so n is read again after each one.
  auto n = static_cast<std::ptrdiff_t>(p.owned());
  bool serial = n < serial_below || omp_get_max_threads() == 1;
  // Per-thread flags on the stack (no allocation in a step) up to 64 threads.
  const auto max_threads = static_cast<std::size_t>(serial ? 1 : omp_get_max_threads());
  std::array<ThreadFlags, 64> stack_flags;
  std::vector<ThreadFlags> heap_flags(max_threads > stack_flags.size() ? max_threads : 0);
  ThreadFlags* const flags = max_threads > stack_flags.size() ? heap_flags.data() : stack_flags.data();
  const PeriodicBox& box = box_;
  const double half_skin = 0.5 * neighbours_.skin();
  const double t_damp = settings_.t_damp;
  const std::size_t max_contacts = settings_.max_contacts;

  // Loop state: every thread advances its own copy identically; thread 0's is kept.
  struct LoopState {
    int s = 0;            // current step of the batch
    bool opened = false;  // its opening kick and drift are done
    double t = 0.0;       // time at the end of step s once opened
    std::uint64_t steps = 0;
    double travelled = 0.0;
    Stop stop = Stop::done;
  };
  LoopState state{0, false, time_, steps_, neighbours_.travelled(), Stop::done};
  const SphereExchange* exchange = exchange_ ? &*exchange_ : nullptr;
  ThreadFlags agreed;  // the flags over all ranks, written by thread 0 between barriers

  for (;;) {
    const ContactExtras extras = contact_extras();
    model_.visit_forces([&](const auto& normal, const auto& tangential) {
      auto region = [&](auto periodic_tag, int tid, int nt, LoopState& st, auto&& barrier) {
        constexpr bool periodic = decltype(periodic_tag)::value;
        const PairKernel<periodic, std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>> pairs(
            normal, tangential, box, settings_.friction, dt, neighbours_, pair_damping_, wall_damping_,
            domain_.walls, wall_mu_, p, settings_.lanes, extras);
        GatherKernel gather(neighbours_, p, settings_.gravity, max_contacts);
        gather.set_rolling(pair_rolling_, wall_rolling_, extras.rolling.active());
        const FreeSphereUpdate update(p, box, dt, max_contacts);
        const std::size_t begin = static_cast<std::size_t>(n * tid / nt);
        const std::size_t end = static_cast<std::size_t>(n * (tid + 1) / nt);
        ThreadFlags& mine = flags[static_cast<std::size_t>(tid)];

        // After the barrier that follows an update: the flags of every thread
        // (and, decomposed, of every rank), the same in every thread.
        auto agreed_flags = [&]() {
          ThreadFlags all;
          for (int k = 0; k < nt; ++k) {
            all.max_speed2 = std::max(all.max_speed2, flags[static_cast<std::size_t>(k)].max_speed2);
            all.bad |= flags[static_cast<std::size_t>(k)].bad;
          }
          if (!exchange) return all;
          if (tid == 0) {
            double v[3] = {all.max_speed2, all.bad & 1 ? 1.0 : 0.0, all.bad & 2 ? 1.0 : 0.0};
            exchange->comm().max(v, 3);
            agreed.max_speed2 = v[0];
            agreed.bad = (v[1] > 0.0 ? 1 : 0) | (v[2] > 0.0 ? 2 : 0);
          }
          barrier();
          return agreed;  // written again only after two more barriers
        };
        // Going on with a step whose spheres drifted: the halo copies follow.
        auto send_halo = [&]() {
          if (!exchange) return;
          if (tid == 0) exchange->update_halo(p);
          barrier();
        };
        // After the flags of a drift: the same decision in every thread.
        // False: leave the region.
        auto opened_step = [&](const ThreadFlags& all) {
          st.opened = true;
          st.t = land && st.s == count - 1 ? final_end : st.t + dt;
          ++st.steps;
          if (all.bad & 1) return st.stop = Stop::position, false;
          st.travelled += std::sqrt(all.max_speed2) * dt;
          if (st.travelled > half_skin) return st.stop = Stop::rebuild, false;
          return true;
        };

        if (!st.opened) {
          mine = update.open_all(begin, end);
          barrier();
          if (!opened_step(agreed_flags())) return;
          send_halo();
        }
        for (;;) {
          pairs.run(static_cast<std::size_t>(n), tid, nt);
          barrier();
          gather.set_gravity_factor(gravity_ramp(st.t, t_damp), settings_.ambient_density);
          const bool next = st.s + 1 < count;
          mine = update.close_and_open(gather, begin, end, next);
          barrier();
          const ThreadFlags all = agreed_flags();
          st.opened = false;
          if (all.bad & 2) return void(st.stop = Stop::contacts);
          if (!next) return void(st.stop = Stop::done);
          ++st.s;
          if (!opened_step(all)) return;
          send_halo();
        }
      };
      auto run = [&](auto periodic_tag) {
        if (serial) {
          region(periodic_tag, 0, 1, state, [] {});
          return;
        }
        const int team = omp_get_max_threads();
        SpinBarrier sync(team);
#pragma omp parallel num_threads(team)
        {
          const int tid = omp_get_thread_num();
          LoopState mine = state;
          if (omp_get_num_threads() == team)
            region(periodic_tag, tid, team, mine, [&sync] { sync.wait(); });
          else  // a smaller team than asked for (thread limit): OpenMP's barrier
            region(periodic_tag, tid, omp_get_num_threads(), mine, [] {
#pragma omp barrier
            });
          if (tid == 0) state = mine;
        }
      };
      if (any_periodic_)
        run(std::true_type{});
      else
        run(std::false_type{});
    });
    if (state.stop != Stop::rebuild) break;
    neighbours_.set_travelled(state.travelled);
    rebuild_neighbours();
    n = static_cast<std::ptrdiff_t>(p.owned());
    serial = serial || n < serial_below;  // the flags above are sized for the team of the start
    state.travelled = neighbours_.travelled();
    state.stop = Stop::done;
  }
  time_ = state.t;
  steps_ = state.steps;
  neighbours_.set_travelled(state.travelled);
  if (state.stop == Stop::position)
    agree_on_failure([&] {
      for (std::size_t i = 0; i < p.owned(); ++i)
        if (!box_.inside(p.position[i])) fail_position(i);
    });
  if (state.stop == Stop::contacts)
    // The spheres already took the opening kick and drift of the next step;
    // the run stops at the time of the failing force evaluation.
    agree_on_failure([&] {
      for (std::size_t i = 0; i < p.owned(); ++i)
        if (contacts_of(i) > max_contacts) fail_contacts(i);
    });
}

}  // namespace laden::dem
