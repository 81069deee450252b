// Statistics of a set of DEM spheres for the monitors: count; mass-weighted
// mean (centre of mass, velocity of the centre of mass), minimum and maximum of
// the centres and velocities; kinetic energy, translational sum 1/2 m |v|^2
// and rotational sum 1/2 I |w|^2 of the spheres (for a clump the sum over its
// members is the rigid body's energy); and the bed height along a direction
// (axis with a sign): the top, the extreme sphere surface, and the level below
// which a fraction of the solid volume lies (each sphere sliced exactly: the
// cap below a level z is pi h^2 (3 r - h) / 3 with h = z - (c - r)), and the
// bed's surface from its solids-fraction profile (bed_surface_level).
// Levels are coordinates along the axis. An empty set has NaN means, extremes
// and levels, and zero energy.
#pragma once
#include <optional>

#include "monitor_sphere_selection.hpp"

namespace laden::run {

struct BedDirection {
  int axis = 2;
  double sign = 1.0;  // +1: up is +axis; -1: up is -axis
};

struct SolidsStatistics {
  std::size_t count = 0;
  Vec3 mean_position, min_position, max_position;
  Vec3 mean_velocity, min_velocity, max_velocity;
  double translational_energy = 0.0, rotational_energy = 0.0;
  double top = 0.0;    // coordinate of the highest sphere surface along the direction
  double level = 0.0;    // NaN without a fraction
  double surface = 0.0;  // NaN unless asked (with_surface)
};

SolidsStatistics solids_statistics(const dem::ParticleStore& store, const SphereSelection& selection,
                                   BedDirection direction, std::optional<double> fraction, bool with_surface = false);

// Translational plus rotational kinetic energy of every owned sphere, J.
double solids_kinetic_energy(const dem::ParticleStore& store);

// The level q (along the direction, q = sign x_axis) below which `fraction` of
// the volume of spheres with centres q_c[i] and radii r[i] lies.
double volume_fraction_level(const std::vector<double>& centres, const std::vector<double>& radii, double fraction);

// The bed's surface: coming down from the top, the first level q where the
// solids fraction, averaged over the cross-section and over a slab one mean
// diameter thick centred at q, reaches half the bed's bulk value. The bulk
// value is the mean over the middle half of the solid volume, between the
// levels q25 and q75 below which 25 % and 75 % of it lies: 0.5 V / (q75 - q25)
// per unit of level (the cross-section's area cancels from the ratio). For
// layers of equal spheres stacked in line it is the top of the stack, so
// 1 - V / (A (q - bottom)) is the packing's own fluid fraction; one sphere
// perched on a bed of n per layer moves it by about r / (1.5 n), the top by
// up to a diameter.
double bed_surface_level(const std::vector<double>& centres, const std::vector<double>& radii);

}  // namespace laden::run
