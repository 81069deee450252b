// FluidParticles::require_consistent: a restored fluid state whose arrays
// disagree in length is refused as a corrupt checkpoint (InputError), before
// the restart recomputes pressures from it (found by the checkpoint fuzz
// target: a short density array was read past its end).
#include <gtest/gtest.h>

#include "errors.hpp"
#include "fluid_particles.hpp"

namespace laden::sph {
namespace {

FluidParticles three_particles() {
  FluidParticles p;
  for (int i = 0; i < 3; ++i) p.add(Vec3{0.1 * i, 0.0, 0.0}, Vec3{}, 1000.0, 1e-3);
  return p;
}

TEST(FluidParticleChecks, AStateThisProgramBuildsPasses) {
  EXPECT_NO_THROW(three_particles().require_consistent(3));
}

TEST(FluidParticleChecks, AShortDensityArrayIsCorrupt) {
  auto p = three_particles();
  p.density.clear();
  EXPECT_THROW(p.require_consistent(3), InputError);
}

TEST(FluidParticleChecks, EveryArrayIsChecked) {
  for (int field = 0; field < 9; ++field) {
    auto p = three_particles();
    switch (field) {
      case 0: p.velocity.pop_back(); break;
      case 1: p.mass.pop_back(); break;
      case 2: p.fluid_fraction.pop_back(); break;
      case 3: p.external_force.pop_back(); break;
      case 4: p.id.pop_back(); break;
      case 5: p.acceleration.pop_back(); break;
      case 6: p.density_rate.pop_back(); break;
      case 7: p.pressure.push_back(0.0); break;
      default: p.owned_count = 4; break;
    }
    EXPECT_THROW(p.require_consistent(3), InputError) << "field " << field;
  }
}

TEST(FluidParticleChecks, TheNeighbourListReferenceMustMatch) {
  EXPECT_THROW(three_particles().require_consistent(2), InputError);
}

}  // namespace
}  // namespace laden::sph
