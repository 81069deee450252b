#include "sph_setup.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "errors.hpp"
#include "lattice.hpp"
#include "simd_choice.hpp"
#include "sph_gravity_relaxation.hpp"
#include "sph_packing.hpp"

namespace laden::run {

namespace {

double required(const Config& config, const std::string& key, const std::string& expected) {
  if (!config.has(key)) config.fail(key, expected + " (required for fluid.method = \"sph\")");
  return config.real(key);
}

sph::SlipCondition slip_condition(const std::string& name) {
  return name == "free-slip" ? sph::SlipCondition::free_slip : sph::SlipCondition::no_slip;
}

std::vector<sph::WallSurface> walls_of(const Config& config, const Domain& domain) {
  for (const auto& wall : config.tables("walls"))
    if (wall.string("fluid") == "inlet" || wall.string("fluid") == "outlet")
      wall.fail("fluid", "no-slip, free-slip, open or none with fluid.method = \"sph\" (inlets and outlets are "
                         "FVM boundaries; an SPH bed is a periodic column driven by a body force)");
  auto walls = sph::walls_from_domain(domain);
  int index = 0;
  for (const auto& c : config.tables("sph.cylinders")) {
    if (norm(c.vec3("axis")) == 0.0) c.fail("axis", "a non-zero direction");
    if (domain.dimension == 2 && (c.vec3("axis").x != 0.0 || c.vec3("axis").y != 0.0))
      c.fail("axis", "[0, 0, 1] in a 2D case");
    walls.push_back(sph::make_cylinder(fmt::format("cylinder{}", index++), c.vec3("center"), c.vec3("axis"),
                                       c.real("radius"), slip_condition(c.string("fluid")), c.vec3("velocity")));
  }
  return walls;
}

// Unit vector "up" (against gravity) and the highest fluid point along it.
double fluid_top(const std::vector<sph::FillBox>& boxes, const Vec3& up, int dimension) {
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& b : boxes) {
    double level = 0.0;
    for (int a = 0; a < dimension; ++a) level += up[a] * (up[a] > 0 ? b.hi[a] : b.lo[a]);
    top = std::max(top, level);
  }
  return top;
}

}  // namespace

SphCase sph_case_from_config(const Config& config, const Domain& domain) {
  SphCase c;
  const int dim = domain.dimension;
  c.spacing = required(config, "sph.spacing", "a particle spacing > 0, m");
  c.smoothing_length = required(config, "sph.smoothing_length", "a smoothing length > 0, m");
  const double sound_speed = required(config, "sph.sound_speed", "a speed of sound > 0, m/s");
  c.kernel = sph::make_kernel(config.string("sph.kernel"), c.smoothing_length, dim);
  c.reference_density = config.real("fluid.density");
  c.dynamic_viscosity = config.real("fluid.viscosity");
  c.gravity = config.vec3("fluid.gravity");
  if (dim == 2) c.gravity.z = 0.0;  // a 2D case lives in the x-y plane

  auto& p = c.parameters;
  p.rates.eos.reference_density = c.reference_density;
  p.rates.eos.sound_speed = sound_speed;
  p.rates.eos.gamma = config.real("sph.eos_gamma");
  p.rates.eos.background_pressure = config.real("sph.background_pressure");
  p.rates.kinematic_viscosity = c.dynamic_viscosity / c.reference_density;
  p.rates.delta_ratio = config.real("sph.viscosity_delta");
  p.rates.gravity = c.gravity;
  p.rates.density_diffusion = config.real("sph.density_diffusion");
  p.rates.artificial_viscosity = config.real("sph.artificial_viscosity");
  p.rates.tangential_pressure_gradient = config.boolean("sph.wall.tangential_pressure_gradient");
  p.rates.wall_pressure_floor = config.boolean("sph.wall.pressure_floor");
  p.rates.wall_min_distance = config.real("sph.wall.min_distance") * c.spacing;
  p.rates.lanes = lane_widths_from_config(config).sph;
  p.spacing = c.spacing;
  p.neighbour_skin = config.real("sph.neighbour_skin") * c.smoothing_length;
  p.time_step.cfl = config.real("sph.dt.cfl");
  p.time_step.viscous = config.real("sph.dt.viscous");
  p.time_step.force = config.real("sph.dt.force");
  if (config.real("sph.dt.max") > 0.0) p.time_step.maximum = config.real("sph.dt.max");
  p.limits.max_density_deviation = config.real("sph.guard.max_density_deviation");
  p.limits.max_speed_ratio = config.real("sph.guard.max_speed_ratio");
  p.limits.warn_speed_ratio = config.real("sph.guard.warn_speed_ratio");
  p.wall_model = config.string("sph.wall.model") == "adami" ? sph::WallModel::adami : sph::WallModel::ghost;

  c.walls = walls_of(config, domain);

  std::vector<sph::FillBox> boxes;
  for (const auto& f : config.tables("sph.fill")) {
    const double s = f.real("spacing") > 0.0 ? f.real("spacing") : c.spacing;
    sph::FillBox box{f.vec3("lo"), f.vec3("hi"), s};
    for (int a = 0; a < dim; ++a)
      if (!(box.hi[a] > box.lo[a])) f.fail("hi", "every component above lo");
    boxes.push_back(box);
  }
  if (boxes.empty()) boxes.push_back({domain.lo, domain.hi, c.spacing});

  const double clearance = config.real("sph.obstacle_clearance") * c.spacing;
  const auto keep = [&](const Vec3& x) {
    if (!domain.inside(x)) return false;
    for (const auto& w : c.walls) {
      const double d = w.tangent_plane(x, domain).distance;
      if (d <= 0.0) return false;
      if (w.shape == sph::WallSurface::Shape::cylinder && d < clearance) return false;
    }
    return true;
  };
  const auto points = sph::fill_lattice(boxes, dim, keep);
  if (points.empty()) config.fail("sph.fill", "boxes that hold at least one fluid particle");

  const bool hydrostatic = config.string("sph.initial_pressure") == "hydrostatic";
  const double g = norm(c.gravity);
  const Vec3 up = g > 0.0 ? -1.0 * c.gravity / g : Vec3{};
  const double top = fluid_top(boxes, up, dim);

  PackingSettings packing;
  packing.steps = config.integer("sph.packing.steps");
  packing.jitter = config.real("sph.packing.jitter");
  packing.pressure = config.real("sph.packing.pressure");
  packing.damping_rate = config.real("sph.packing.damping_rate");
  std::vector<Vec3> positions;
  if (packing.steps > 0) {
    PackingInput input{p, &c.kernel, c.walls, points, c.spacing, c.reference_density};
    if (g > 0.0) add_packing_lid(input.walls, up, top);
    positions = pack_lattice(input, domain, packing);
  } else {
    for (const auto& pt : points) positions.push_back(pt.position);
  }

  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto& pt = points[k];
    double rho = sph::lattice_density(c.reference_density, c.spacing, pt, dim);
    if (hydrostatic && g > 0.0) {
      const double depth = std::max(0.0, top - dot(up, positions[k]));
      rho *= p.rates.eos.density_at(p.rates.eos.background_pressure + c.reference_density * g * depth) /
             c.reference_density;
    }
    c.particles.add(positions[k], Vec3{}, rho, rho * pt.cell_volume);
  }

  // The second stage relaxes the packed fill: with sph.packing.steps = 0 the
  // case starts on the lattice as generated, both stages off.
  GravityRelaxationSettings relaxation;
  relaxation.duration = packing.steps > 0 ? config.real("sph.packing.gravity_duration") : 0.0;
  relaxation.damping_rate = config.real("sph.packing.gravity_damping_rate");
  sph::WcsphParameters relaxing = p;
  relaxing.rates.gravity = c.gravity;  // the case's, whatever a delayed body force does in the run
  c.particles = relax_under_gravity(relaxing, c.kernel, domain, c.walls, std::move(c.particles), relaxation);
  return c;
}

}  // namespace laden::run
