// The DEM solver: Newton's law for each sphere, eq:sp_newton,
//   m_i du_i/dt = F_i^c + F_i^g + F_i^int,
// with contact forces summed over neighbours (eq:ContactSum) and walls,
// gravity ramped by eq:f_g_damping / eq:t_damp, and F^int an external force
// array the coupling fills (ParticleStore::external_force). Torque comes from
// the tangential contact forces. Rigid clumps move as one body.
//
// Time integration: velocity Verlet (kick-drift-force-kick), second order;
// contact forces use the half-step velocities, as in LAMMPS. A coupled driver
// calls advance(dt_fluid), which takes the sub-steps needed.
//
// Deterministic: for given inputs the results are bit-identical for any thread
// count (pair forces are stored per pair, then gathered in a fixed order).
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "clumps.hpp"
#include "contact_model.hpp"
#include "contact_pair_list.hpp"
#include "domain.hpp"
#include "particle_store.hpp"
#include "periodic_box.hpp"
#include "contact_extras.hpp"
#include "sphere_exchange.hpp"
#include "sphere_insertion.hpp"
#include "wall_loads.hpp"

namespace laden::dem {

struct SolverSettings {
  double time_step = 0.0;        // s
  double skin = 0.0;             // neighbour-list skin, m
  Vec3 gravity{0.0, 0.0, -9.81}; // m/s^2
  double t_damp = 0.0;           // eq:t_damp ramp time, 0 = no ramp
  double ambient_density = 0.0;  // rho_amb in eq:f_g_damping (rho_f when coupled)
  double friction = 0.5;         // sphere-sphere Coulomb coefficient
  double wall_friction = 0.5;    // sphere-wall, for walls without their own
  std::size_t max_contacts = 32; // per sphere, beyond that: NumericalError
  int sort_interval = 1;         // sort by cell every N neighbour rebuilds, 0 = never
  int lanes = 4;                 // contact lanes (contact_lanes.hpp): 2 or 4, from case.simd; the same bits either way
};

struct ContactCounts {
  std::size_t pairs = 0;  // sphere-sphere contacts
  std::size_t walls = 0;  // sphere-wall contacts
  double max_overlap_ratio = 0.0;  // largest overlap / smaller radius
};

class DemSolver {
 public:
  // Builds clumps from the spheres' clump indices, the neighbour list and the
  // forces at t = 0. Throws InputError (e.g. a periodic axis too short);
  // std::invalid_argument for settings no case can give (lanes that do not
  // run here: case.simd is checked before).
  // With a decomposition (sphere_exchange.hpp) this rank keeps the spheres
  // in its box and steps with the others; every rank passes the same spheres.
  // InputError for a rank grid whose boxes are thinner than the reach, or
  // with clumps (one rank only).
  DemSolver(const Domain& domain, ContactModel model, SolverSettings settings, ParticleStore particles,
            std::optional<Decomposition> decomposition = std::nullopt);

  // One velocity-Verlet step of dt. Throws NumericalError on NaN, a sphere
  // leaving the domain or too many contacts per sphere.
  void step(double dt);
  void step() { step(settings_.time_step); }
  // One step that ends exactly at time t (> time()); drivers use it to land on
  // output, checkpoint and end times.
  void step_to(double t);
  // Sub-steps of at most time_step that cover interval exactly; returns their number.
  int advance(double interval);

  double time() const { return time_; }
  std::uint64_t step_count() const { return steps_; }
  double time_step() const { return settings_.time_step; }
  double gravity_factor() const;  // xi(t) of eq:t_damp, now

  ParticleStore& particles() { return particles_; }
  const ParticleStore& particles() const { return particles_; }
  const ClumpSet& clumps() const { return clumps_; }
  const ContactPairList& neighbours() const { return neighbours_; }
  const ContactModel& contact_model() const { return model_; }
  const SolverSettings& settings() const { return settings_; }
  const Domain& domain() const { return domain_; }
  void set_ambient_density(double rho) { settings_.ambient_density = rho; }
  // Pouring ([[solids.insert]] with a rate): at the start of every step,
  // step_to and advance, the spheres due are added where they fit.
  void set_inserter(SphereInserter inserter);
  bool pours() const { return inserter_.has_value(); }

  // Over all ranks (collective in a decomposed run).
  ContactCounts contact_counts() const;
  // A decomposed run's contact histories from every rank at rank 0 (sorted,
  // one per contact; empty elsewhere). Collective.
  ContactRecords gathered_records() const;
  // Continues a decomposed run from its state as one record, whatever the
  // rank count it was saved at: `spheres` (all of them, as gather_by_id
  // gives them), `records` (gathered_records'), the time and step count.
  // Each rank keeps the spheres of its box; the halo and the pair list are
  // built again. Collective.
  void restore_gathered(ParticleStore spheres, const ContactRecords& records, double time, std::uint64_t steps);
  // The rank exchange of a decomposed run, nullptr on one rank.
  const SphereExchange* exchange() const { return exchange_ ? &*exchange_ : nullptr; }
  const BalanceRecord& balance_record() const { return balance_; }
  // What the spheres put on each wall of domain().walls now (wall_loads.hpp).
  // Over all ranks (collective in a decomposed run).
  WallLoads wall_loads() const;
  // Tangential history of sphere i with wall w (zero when not in contact).
  Vec3 wall_history(std::size_t i, std::size_t w) const {
    return neighbours_.wall_history_of(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(w));
  }

  // InputError when the state read from a checkpoint does not hang together
  // (array lengths, indices in range): checked before any step uses it.
  void require_consistent_state() const;

  // Every piece of state a bit-exact restart needs, in a fixed order.
  template <class Visitor> void visit_state(Visitor&& v) {
    v(time_); v(steps_);
    particles_.visit_state(v);
    clumps_.visit_state(v);
    neighbours_.visit_state(v);
    v(pair_damping_); v(wall_damping_);
    if (model_.hertz()) { v(pair_hertz_); v(wall_hertz_); }
    if (model_.rolling.per_contact()) { v(pair_rolling_factors_); v(wall_rolling_factors_); }
    if (inserter_) inserter_->visit_state(v);  // after the rest: a case without pouring keeps its layout
    // The material of each sphere by id grows as spheres are poured.
    if (inserter_ && !model_.materials.empty()) v(model_.materials.sphere_material);
    neighbours_.build_derived(particles_.id);  // after a restart load
  }

 private:
  // Per-step path (used with clumps): one step of dt ending at t_end.
  void advance_step(double dt, double t_end);
  // Batched path without clumps (dem_solver_batch.cpp): count steps of dt in
  // one parallel region; with land, the last one ends exactly at final_end.
  void advance_free(int count, double dt, bool land, double final_end);
  // carry: the histories to start from (a restore), else the current list's.
  void rebuild_neighbours(const ContactRecords* carry = nullptr);
  void rolling_factors();  // of each candidate contact, at a rebuild
  void pour();
  // Contact, gravity and external forces at the current state; with
  // half_kick > 0 also the closing half kick of free spheres.
  void compute_forces(double dt_history, double half_kick);
  template <bool Periodic, class N, class T>
  void pair_forces(const N& normal, const T& tangential, double dt_history);
  void gather_forces(double half_kick);
  // Pointers to the Hertz factors and rolling torques the pair kernel uses.
  ContactExtras contact_extras();
  // Runs a local check that may throw NumericalError; in a decomposed run
  // every rank then throws the lowest failing rank's message.
  void agree_on_failure(const std::function<void()>& check) const;
  // InputError for a grid this case cannot run on; sets min_box_width_.
  void check_decomposition(const Decomposition& d, double reach);
  void keep_spheres_of_this_rank(ParticleStore& spheres) const;
  [[noreturn]] void fail_position(std::size_t i) const;
  [[noreturn]] void fail_velocity(std::size_t i) const;
  [[noreturn]] void fail_contacts(std::size_t i) const;
  std::size_t contacts_of(std::size_t i) const;

  Domain domain_;
  ContactModel model_;
  SolverSettings settings_;
  ParticleStore particles_;
  ClumpSet clumps_;
  ContactPairList neighbours_;
  PeriodicBox box_;
  std::vector<double> pair_damping_, wall_damping_;  // c_n per candidate contact
  std::vector<double> pair_hertz_, wall_hertz_;      // HertzFactors per candidate contact (hertz)
  std::vector<Vec3> pair_rolling_, wall_rolling_;    // rolling torque on the first partner (rolling resistance)
  std::vector<double> pair_rolling_factors_, wall_rolling_factors_;  // mu_r, I_r per candidate contact
  std::vector<double> wall_mu_;
  std::optional<SphereInserter> inserter_;
  std::optional<SphereExchange> exchange_;
  std::uint64_t balance_interval_ = 0, last_balance_step_ = 0;
  std::array<double, 3> min_box_width_{};  // of the rank grid's boxes (check_decomposition)
  BalanceRecord balance_;
  void measure_balance();
  bool any_periodic_ = false;
  double time_ = 0.0;
  std::uint64_t steps_ = 0;
};

}  // namespace laden::dem
