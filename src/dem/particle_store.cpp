#include "particle_store.hpp"

#include <stdexcept>
#include <string>

#include "errors.hpp"

namespace laden::dem {

std::size_t ParticleStore::add(const SphereSpec& s) {
  if (owned_ != size()) throw std::logic_error("ParticleStore::add after halo copies were appended");
  if (!(s.radius > 0.0) || !(s.density > 0.0))
    throw std::invalid_argument("ParticleStore::add: radius and density must be positive");
  const double v = sphere_volume(s.radius);
  const double m = s.density * v;
  position.push_back(s.position);
  velocity.push_back(s.fixed ? Vec3{} : s.velocity);
  angular_velocity.push_back(s.fixed ? Vec3{} : s.angular_velocity);
  force.push_back({});
  torque.push_back({});
  external_force.push_back({});
  radius.push_back(s.radius);
  density.push_back(s.density);
  volume.push_back(v);
  mass.push_back(m);
  moment_of_inertia.push_back(0.4 * m * s.radius * s.radius);
  inverse_mass.push_back(1.0 / m);
  inverse_moment_of_inertia.push_back(1.0 / moment_of_inertia.back());
  contact_inverse_mass.push_back(s.fixed ? 0.0 : 1.0 / m);
  id.push_back(next_id_++);
  fixed.push_back(s.fixed ? 1 : 0);
  clump.push_back(s.clump);
  owned_ = size();
  return owned_ - 1;
}

namespace {

template <class T, class Scratch>
void apply(std::vector<T>& field, std::span<const std::uint32_t> new_to_old, Scratch& scratch) {
  scratch.resize(new_to_old.size());
  for (std::size_t i = 0; i < new_to_old.size(); ++i) scratch[i] = field[new_to_old[i]];
  std::copy(scratch.begin(), scratch.end(), field.begin());
}

}  // namespace

void ParticleStore::permute(std::span<const std::uint32_t> new_to_old) {
  if (new_to_old.size() != owned_) throw std::logic_error("ParticleStore::permute: size differs from owned()");
  for (auto* f : {&position, &velocity, &angular_velocity, &force, &torque, &external_force})
    apply(*f, new_to_old, scratch_vec3_);
  for (auto* f : {&radius, &density, &volume, &mass, &moment_of_inertia, &inverse_mass, &inverse_moment_of_inertia,
                  &contact_inverse_mass})
    apply(*f, new_to_old, scratch_real_);
  apply(id, new_to_old, scratch_id_);
  apply(fixed, new_to_old, scratch_flag_);
  apply(clump, new_to_old, scratch_clump_);
  if (!drag_coefficient.empty()) {
    apply(drag_coefficient, new_to_old, scratch_real_);
    apply(drag_velocity, new_to_old, scratch_vec3_);
  }
}

void ParticleStore::drop_halo() {
  visit_sphere_arrays([this](auto& field) { field.resize(owned_); });
}

void ParticleStore::keep_owned(std::span<const std::uint8_t> keep) {
  if (keep.size() != owned_) throw std::logic_error("ParticleStore::keep_owned: one flag per owned sphere");
  drop_halo();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < owned_; ++i) kept += keep[i] != 0;
  visit_sphere_arrays([&](auto& field) {
    std::size_t k = 0;
    for (std::size_t i = 0; i < owned_; ++i)
      if (keep[i]) field[k++] = field[i];
    field.resize(kept);
  });
  owned_ = kept;
}

void ParticleStore::set_owned(std::size_t owned) {
  if (owned > size()) throw std::logic_error("ParticleStore::set_owned beyond the spheres");
  owned_ = owned;
}

std::size_t ParticleStore::index_of(std::int64_t sphere_id) const {
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] == sphere_id) return i;
  return id.size();
}

void ParticleStore::require_consistent(std::size_t clumps) const {
  const std::size_t n = size();
  const bool same = velocity.size() == n && angular_velocity.size() == n && force.size() == n &&
                    torque.size() == n && external_force.size() == n && radius.size() == n && density.size() == n &&
                    volume.size() == n && mass.size() == n && moment_of_inertia.size() == n &&
                    inverse_mass.size() == n && inverse_moment_of_inertia.size() == n &&
                    contact_inverse_mass.size() == n && id.size() == n && fixed.size() == n && clump.size() == n;
  const auto fail = [](const std::string& what) {
    throw InputError("checkpoint: the DEM spheres are inconsistent (" + what +
                     "); expected a checkpoint this program wrote");
  };
  if (!same) fail("arrays of different lengths");
  if (owned_ > n) fail("more owned spheres than spheres");
  for (std::size_t i = 0; i < n; ++i)
    if (clump[i] != no_clump && (clump[i] < 0 || std::size_t(clump[i]) >= clumps)) fail("a clump index out of range");
}

}  // namespace laden::dem
