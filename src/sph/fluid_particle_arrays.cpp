// FluidParticles' whole-array operations: what a rank does to its particles
// when some move to another rank (fluid_exchange.cpp).
#include <stdexcept>

#include "fluid_particles.hpp"

namespace laden::sph {

void FluidParticles::drop_halo() {
  visit_arrays([&](auto& field) { field.resize(owned_count); });
}

void FluidParticles::keep_owned(const std::vector<std::uint8_t>& keep) {
  if (size() != owned_count || keep.size() != owned_count)
    throw std::logic_error("FluidParticles::keep_owned with halo copies or a mask of another size");
  std::size_t kept = 0;
  visit_arrays([&](auto& field) {
    std::size_t j = 0;
    for (std::size_t i = 0; i < field.size(); ++i)
      if (keep[i]) field[j++] = field[i];
    field.resize(j);
    kept = j;
  });
  owned_count = kept;
}

void FluidParticles::permute(const std::vector<std::uint32_t>& new_to_old) {
  if (size() != owned_count || new_to_old.size() != owned_count)
    throw std::logic_error("FluidParticles::permute with halo copies or an order of another size");
  visit_arrays([&](auto& field) {
    auto old = field;
    for (std::size_t k = 0; k < new_to_old.size(); ++k) field[k] = old[new_to_old[k]];
  });
}

}  // namespace laden::sph
