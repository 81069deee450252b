// A read-only view of a fluid for the monitors (monitor_set.hpp): values at a
// point, means over a plane or slab and over a box, the fluid's extent along
// an axis and its kinetic energy. One implementation per fluid method:
// SphFluidFields (sph_fluid_fields.hpp) and FvmFluidFields (fvm_fluid_fields.hpp).
// Velocities are the interstitial fluid velocity u; "superficial" is eps u.
// A quantity with no fluid to average (an empty slab, a probe above a free
// surface) is NaN.
#pragma once
#include <optional>
#include <string>

#include "vec3.hpp"

namespace laden::run {

struct FluidPointValues {
  Vec3 velocity;              // u, m/s
  double pressure = 0.0;      // Pa
  double fluid_fraction = 1.0;
  double density = 0.0;       // physical density rho_bar / eps, kg/m^3; NaN without has_density()
};

struct FluidPlaneValues {
  Vec3 velocity;
  double pressure = 0.0;
  double fluid_fraction = 1.0;
};

struct FluidBoxValues {
  double fluid_fraction = 1.0;  // volume mean of eps
  Vec3 superficial_velocity;    // volume mean of eps u
  Vec3 interstitial_velocity;   // superficial / eps
};

class FluidFields {
 public:
  virtual ~FluidFields() = default;
  virtual std::string method() const = 0;  // "sph" or "fvm"
  virtual bool has_density() const = 0;    // the fluid carries its own density (SPH)
  // Interpolated values at x (a point of the domain).
  virtual FluidPointValues at(const Vec3& x) const = 0;
  // Mean over the plane x_axis = level, or the slab |x_axis - level| < thickness / 2;
  // each method says what it does without a thickness.
  virtual FluidPlaneValues plane_mean(int axis, double level, std::optional<double> thickness) const = 0;
  // Volume means over the box [lo, hi].
  virtual FluidBoxValues box_mean(const Vec3& lo, const Vec3& hi) const = 0;
  // Largest (max_side) or smallest fluid coordinate along the axis; a method
  // without a free surface throws std::logic_error (monitors refuse it as input).
  virtual double extent(int axis, bool max_side) const = 0;
  virtual double kinetic_energy() const = 0;  // J (2D: per unit depth)
};

}  // namespace laden::run
