#include "fvm_setup.hpp"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "errors.hpp"

namespace laden::run {

fvm::Grid fvm_grid_from_config(const Config& config, const Domain& domain) {
  if (!config.has("fvm.cells")) config.fail("fvm.cells", "[nx, ny, nz] cells per axis, required for fluid.method = \"fvm\"");
  const auto values = config.reals("fvm.cells");
  std::array<int, 3> cells{};
  for (int a = 0; a < 3; ++a) {
    if (!(values[a] >= 1.0) || std::floor(values[a]) != values[a] || values[a] > 4096.0)
      config.fail("fvm.cells", "three whole numbers of cells between 1 and 4096");
    cells[a] = static_cast<int>(values[a]);
  }
  if (domain.dimension == 2 && cells[2] != 1) config.fail("fvm.cells", "nz = 1 for a 2D case");
  fvm::Grid grid = fvm::grid_from_domain(domain, cells);
  if (!config.has("fvm.grid_hi")) return grid;
  // A grid below the domain's upper corner: same lower corner and face kinds.
  const Vec3 hi = config.vec3("fvm.grid_hi");
  for (int a = 0; a < 3; ++a) {
    if (!(hi[a] > grid.lo()[a]) || hi[a] > grid.hi()[a] * (1.0 + 1e-12))
      config.fail("fvm.grid_hi", fmt::format("a corner above the domain's lower corner and at most its upper corner "
                                             "[{}, {}, {}] m", grid.hi().x, grid.hi().y, grid.hi().z));
    if (grid.periodic(a) && std::abs(hi[a] - grid.hi()[a]) > 1e-12 * std::abs(grid.hi()[a]))
      config.fail("fvm.grid_hi", fmt::format("the domain's upper bound {} m along periodic axis {}", grid.hi()[a],
                                             "xyz"[a]));
  }
  std::array<fvm::BoundaryFace, 6> faces;
  for (int f = 0; f < 6; ++f) faces[f] = grid.face(f / 2, f % 2);
  return fvm::Grid(grid.lo(), hi, cells, faces);
}

coupling::PorosityMappingSettings fvm_porosity_mapping_from_config(const Config& config, const fvm::Grid& grid) {
  coupling::PorosityMappingSettings s;
  s.mapping = config.string("fvm.porosity.mapping") == "smoothed" ? coupling::PorosityMapping::smoothed
                                                                   : coupling::PorosityMapping::transfer_grid;
  s.subcells_per_axis = static_cast<int>(config.integer("fvm.subcells"));
  const double L = config.real("fvm.porosity.smoothing_length");
  for (int a = 0; a < 3; ++a) {
    s.half_width[a] = L > 0.0 ? L : grid.h(a);
    if (s.mapping == coupling::PorosityMapping::smoothed && s.half_width[a] > grid.hi()[a] - grid.lo()[a])
      config.fail("fvm.porosity.smoothing_length",
                  fmt::format("at most the grid length {} m along axis {}", grid.hi()[a] - grid.lo()[a], "xyz"[a]));
  }
  // The kernel folds at the DEM-only planes normal to a bounded axis inside the grid (a distributor plate).
  for (const WallPlane& w : domain_from_config(config).walls) {
    if (w.kind != WallKind::none) continue;
    for (int a = 0; a < 3; ++a) {
      const double p = w.point[a];
      if (std::abs(std::abs(w.normal[a]) - 1.0) < 1e-12 && !grid.periodic(a) && p > grid.lo()[a] && p < grid.hi()[a])
        s.mirror_planes[a].push_back(p);
    }
  }
  return s;
}

fvm::FvmSettings fvm_settings_from_config(const Config& config) {
  fvm::FvmSettings s;
  s.density = config.real("fluid.density");
  s.viscosity = config.real("fluid.viscosity");
  // fvm.mean_pressure_gradient G: -eps G per volume on the fluid, an acceleration -G / rho_f added to g.
  s.gravity = config.vec3("fluid.gravity") - config.vec3("fvm.mean_pressure_gradient") / s.density;
  s.courant = config.real("fvm.courant");
  s.drag_share_source = config.string("fvm.momentum_exchange") == "drag_share";
  if (config.real("fvm.max_dt") > 0.0) s.max_dt = config.real("fvm.max_dt");
  s.convection = fvm::convection_scheme_from_name(config.string("fvm.convection"));
  s.pressure_solver = config.string("fvm.pressure_solver");
  s.pressure.tolerance = config.real("fvm.pressure_tolerance");
  s.pressure.max_iterations = static_cast<int>(config.integer("fvm.pressure_max_iterations"));
  s.pressure_norm_full = config.string("fvm.pressure_residual") == "full_pressure";
  s.momentum_solver = config.string("fvm.momentum_solver");
  s.momentum.tolerance = config.real("fvm.momentum_tolerance");
  s.divergence_courant = config.real("fvm.divergence_courant");
  s.max_unconverged_solves = static_cast<int>(config.integer("fvm.max_unconverged_solves"));
  return s;
}

fvm::VelocitySampling fvm_velocity_sampling(const Config& config) {
  return config.string("fvm.velocity_sampling") == "trilinear" ? fvm::VelocitySampling::trilinear
                                                               : fvm::VelocitySampling::cell;
}

void apply_fvm_initial_conditions(const Config& config, fvm::FvmSolver& solver) {
  const Vec3 G = config.vec3("fvm.mean_pressure_gradient");
  for (int a = 0; a < 3; ++a)
    if (G[a] != 0.0 && !solver.grid().periodic(a))
      config.fail("fvm.mean_pressure_gradient",
                  fmt::format("zero along the bounded axis {} (a bounded axis carries its pressure gradient)",
                              "xyz"[a]));
  const Vec3 u0 = config.vec3("fvm.initial_velocity");
  solver.set_velocity([u0](const Vec3&) { return u0; });
  if (!config.boolean("fvm.hydrostatic_initial_pressure")) return;
  const fvm::Grid& grid = solver.grid();
  // Reference point: the centre of the first open face or outlet, else the lower corner.
  Vec3 reference = grid.lo();
  double reference_pressure = 0.0;
  bool found = false;
  for (int f = 0; f < 6 && !found; ++f) {
    const int axis = f / 2, side = f % 2;
    if (!fvm::fixed_pressure(grid.face(axis, side).kind)) continue;
    reference = 0.5 * (grid.lo() + grid.hi());
    reference[axis] = side == 0 ? grid.lo()[axis] : grid.hi()[axis];
    reference_pressure = grid.face(axis, side).pressure;
    found = true;
  }
  Vec3 g = config.vec3("fluid.gravity");
  for (int a = 0; a < 3; ++a)
    if (grid.periodic(a)) g[a] = 0.0;  // no hydrostatic gradient along a periodic axis
  const double rho = solver.settings().density;
  solver.set_pressure([=](const Vec3& x) { return reference_pressure + rho * dot(g, x - reference); });
}

std::vector<double> PorousZone::implicit_coefficient(const fvm::FvmSolver& solver) const {
  const fvm::Grid& grid = solver.grid();
  const double r = 0.5 * sphere_diameter;
  const double sphere_volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double spheres_per_volume = (1.0 - fluid_fraction) / sphere_volume;
  std::vector<double> K(cell_count, 0.0);
  coupling::DragInput in;
  in.diameter = sphere_diameter;
  in.fluid_fraction = fluid_fraction;
  in.fluid_density = solver.settings().density;
  in.fluid_viscosity = solver.settings().viscosity;
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) {
        const std::size_t c = grid.cell_id(i, j, k);
        if (!inside[c]) continue;
        in.relative_velocity = solver.cell_velocity(i, j, k);  // spheres at rest
        K[c] = spheres_per_volume * drag->evaluate(in).coefficient;
      }
  return K;
}

Vec3 PorousZone::mean_velocity(const fvm::FvmSolver& solver) const {
  const fvm::Grid& grid = solver.grid();
  Vec3 sum;
  std::size_t count = 0;
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i)
        if (inside[grid.cell_id(i, j, k)]) {
          sum += solver.cell_velocity(i, j, k);
          ++count;
        }
  return count ? sum / double(count) : sum;
}

std::unique_ptr<PorousZone> make_porous_zone(const Config& config, fvm::FvmSolver& solver) {
  if (!config.boolean("fvm.porous_zone.enabled")) return nullptr;
  const fvm::Grid& grid = solver.grid();
  auto zone = std::make_unique<PorousZone>();
  const Vec3 lo = config.has("fvm.porous_zone.lo") ? config.vec3("fvm.porous_zone.lo") : grid.lo();
  const Vec3 hi = config.has("fvm.porous_zone.hi") ? config.vec3("fvm.porous_zone.hi") : grid.hi();
  zone->fluid_fraction = config.real("fvm.porous_zone.fluid_fraction");
  zone->sphere_diameter = config.real("fvm.porous_zone.sphere_diameter");
  zone->drag = coupling::make_drag_law_registry().make(config.string("coupling.drag"), config);
  zone->cell_count = grid.cell_count();
  zone->inside.assign(grid.cell_count(), 0);
  std::vector<double> eps(grid.cell_count(), 1.0);
  std::size_t cells_inside = 0;
  for (int k = 0; k < grid.n(2); ++k)
    for (int j = 0; j < grid.n(1); ++j)
      for (int i = 0; i < grid.n(0); ++i) {
        const Vec3 x = grid.cell_centre(i, j, k);
        bool in = true;
        for (int a = 0; a < 3; ++a) in = in && x[a] >= lo[a] && x[a] <= hi[a];
        if (!in) continue;
        const std::size_t c = grid.cell_id(i, j, k);
        zone->inside[c] = 1;
        eps[c] = zone->fluid_fraction;
        ++cells_inside;
      }
  if (cells_inside == 0) config.fail("fvm.porous_zone.lo", "a zone that holds at least one cell centre");
  solver.initialise_fluid_fraction(eps);
  return zone;
}

}  // namespace laden::run
