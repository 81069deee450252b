// Structure-of-arrays store of DEM spheres (paper, section "Governing
// equations of the solid phase"). Index range [0, owned) holds the spheres this
// process integrates; [owned, size) is reserved for halo copies (periodic
// copies of the spheres of neighbouring ranks, sphere_exchange.hpp), so the
// loops serve a decomposed run unchanged. Periodic contacts use the minimum
// image of the raw positions, on one rank and across ranks alike.
//
// The solver reorders spheres by cell now and then for memory locality; the
// stable name of a sphere is its id, not its index.
#pragma once
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "vec3.hpp"

namespace laden::dem {

inline constexpr std::int32_t no_clump = -1;

// One sphere as a generator describes it.
struct SphereSpec {
  Vec3 position;
  Vec3 velocity;
  Vec3 angular_velocity;
  double radius = 0.0;
  double density = 0.0;
  bool fixed = false;
  std::int32_t clump = no_clump;  // index of the rigid clump it belongs to
};

struct ParticleStore {
  std::vector<Vec3> position, velocity, angular_velocity;
  std::vector<Vec3> force, torque;   // totals of the last force evaluation
  std::vector<Vec3> external_force;  // F_int of eq:sp_newton, filled by the coupling
  bool external_force_active = false;  // set by whoever fills external_force
  // Drag integrated through the DEM kicks (coupling.drag_integration =
  // "implicit", drag_kick.hpp): the force K_i (u_i - v_i), K_i = beta_i / eps_i
  // (N s/m) and u_i = u_f,i of the last fluid sample, on top of external_force.
  // Empty when the drag is held in external_force. Filled by the coupling
  // before each advance, so not part of the state a checkpoint keeps.
  std::vector<double> drag_coefficient;
  std::vector<Vec3> drag_velocity;
  std::vector<double> radius, density, volume, mass, moment_of_inertia;
  std::vector<double> inverse_mass, inverse_moment_of_inertia;  // of the sphere itself
  // 1/m of the body the sphere belongs to (its clump's mass for clump members),
  // 0 for fixed spheres: the effective mass of a contact is 1/(1/m_i + 1/m_j).
  std::vector<double> contact_inverse_mass;
  std::vector<std::int64_t> id;
  std::vector<std::uint8_t> fixed;
  std::vector<std::int32_t> clump;

  std::size_t owned() const { return owned_; }
  std::size_t size() const { return position.size(); }

  // Appends an owned sphere (before any halo) and returns its index.
  std::size_t add(const SphereSpec& sphere);
  // Reorders the owned spheres: new index i holds what was at new_to_old[i].
  void permute(std::span<const std::uint32_t> new_to_old);
  // Index of the sphere with this id, or size() when absent. Linear search.
  std::size_t index_of(std::int64_t sphere_id) const;

  // Every per-sphere array, in a fixed order (what a sphere that moves to
  // another rank takes along; permute, keep and truncate work on them all).
  template <class Visitor> void visit_sphere_arrays(Visitor&& v) {
    v(position); v(velocity); v(angular_velocity); v(force); v(torque); v(external_force);
    v(radius); v(density); v(volume); v(mass); v(moment_of_inertia); v(inverse_mass); v(inverse_moment_of_inertia);
    v(contact_inverse_mass);
    v(id); v(fixed); v(clump);
  }
  // Drops the halo copies: size() becomes owned().
  void drop_halo();
  // Keeps the owned spheres with keep[i] != 0, in their order (no halo then).
  void keep_owned(std::span<const std::uint8_t> keep);
  // After spheres were appended to every array (a sphere exchange): the
  // first `owned` are owned, the rest halo copies.
  void set_owned(std::size_t owned);

  // InputError when the arrays of a checkpoint read in differ in length, or
  // owned() or a clump index is out of range (clumps: the clump count).
  void require_consistent(std::size_t clumps) const;

  template <class Visitor> void visit_state(Visitor&& v) {
    v(position); v(velocity); v(angular_velocity); v(force); v(torque); v(external_force);
    v(radius); v(density); v(volume); v(mass); v(moment_of_inertia); v(inverse_mass); v(inverse_moment_of_inertia);
    v(contact_inverse_mass);
    v(id); v(fixed); v(clump);
    v(external_force_active); v(owned_); v(next_id_);
  }

 private:
  std::size_t owned_ = 0;
  std::int64_t next_id_ = 0;
  std::vector<Vec3> scratch_vec3_;
  std::vector<double> scratch_real_;
  std::vector<std::int64_t> scratch_id_;
  std::vector<std::uint8_t> scratch_flag_;
  std::vector<std::int32_t> scratch_clump_;
};

inline double sphere_volume(double radius) { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }

}  // namespace laden::dem
