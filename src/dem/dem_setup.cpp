#include "dem_setup.hpp"

#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "errors.hpp"
#include "simd_choice.hpp"
#include "sphere_generators.hpp"

namespace laden::dem {

void declare_keys(Schema& s) {
  // Solid phase: physics shared by every fluid method.
  s.real("solids.diameter", 0.004, "default sphere diameter d, m (the paper's spheres: 0.004)").positive();
  s.real("solids.density", 1200.0, "default solid density rho_s, kg/m^3 (the paper: 1200)").positive();
  s.vec3("solids.gravity", Vec3{0.0, 0.0, -9.81}, "gravitational acceleration g on the solids, m/s^2");
  s.real("solids.t_damp", 0.0, "gravity ramp time t_damp of eq:t_damp, s; 0: full gravity from the start")
      .non_negative();
  s.real("solids.ambient_density", 0.0,
         "rho_amb of eq:f_g_damping for DEM alone, kg/m^3 (coupled runs use fluid.density)")
      .non_negative();

  s.table_array("solids.blocks", "lattice blocks of spheres (the paper's porous block: 21 x 21 x 10)");
  s.vec3("solids.blocks[].origin", "centre of the first sphere (lowest x, y, z), m");
  s.reals("solids.blocks[].counts", {1.0, 1.0, 1.0}, "number of spheres along x, y, z").size(3);
  s.real("solids.blocks[].spacing", "centre distance of neighbouring spheres, m; default: the diameter")
      .positive()
      .optional();
  s.real("solids.blocks[].diameter", "sphere diameter, m; default: solids.diameter").positive().optional();
  s.real("solids.blocks[].density", "solid density, kg/m^3; default: solids.density").positive().optional();
  s.vec3("solids.blocks[].velocity", Vec3{}, "initial velocity, m/s");
  s.vec3("solids.blocks[].angular_velocity", Vec3{}, "initial angular velocity (of the clump, or of each sphere), 1/s");
  s.boolean("solids.blocks[].clump", false, "the block is one rigid clump");
  s.boolean("solids.blocks[].fixed", false, "the spheres never move");
  s.real("solids.blocks[].jitter", 0.0, "random offset of each sphere, fraction of the gap between spheres")
      .range(0.0, 1.0);
  s.integer("solids.blocks[].seed", 1, "random seed of the jitter").non_negative();

  s.table_array("solids.spheres", "single spheres");
  s.vec3("solids.spheres[].position", "centre, m");
  s.vec3("solids.spheres[].velocity", Vec3{}, "initial velocity, m/s");
  s.vec3("solids.spheres[].angular_velocity", Vec3{}, "initial angular velocity, 1/s");
  s.real("solids.spheres[].diameter", "diameter, m; default: solids.diameter").positive().optional();
  s.real("solids.spheres[].density", "density, kg/m^3; default: solids.density").positive().optional();
  s.boolean("solids.spheres[].fixed", false, "the sphere never moves");
  s.integer("solids.spheres[].clump", -1, "spheres with the same clump number >= 0 form one rigid clump")
      .at_least(-1);

  // DEM method.
  s.string("dem.normal_model", "linear", "normal contact model").one_of(normal_models().names());
  s.string("dem.damping_model", "restitution", "normal damping model").one_of(damping_models().names());
  s.string("dem.tangential_model", "linear_coulomb", "tangential contact model").one_of(tangential_models().names());
  s.real("dem.kn", "normal stiffness k_n, N/m; or give dem.collision_time").positive().optional();
  s.real("dem.collision_time", "contact time t_c of two solids.diameter spheres, s; k_n is derived from it")
      .positive()
      .optional();
  s.real("dem.restitution", 0.5, "restitution coefficient e (damping_model = restitution)").range(1e-6, 1.0);
  s.real("dem.gamma_n", 0.0, "normal damping rate gamma_n, 1/s, force m_eff gamma_n v_n (damping_model = viscous)")
      .non_negative();
  s.real("dem.kt", "tangential stiffness k_t, N/m; default: 2/7 k_n").positive().optional();
  s.real("dem.tangential_damping", 0.5, "tangential damping coefficient as a fraction of the normal one")
      .non_negative();
  s.real("dem.friction", 0.5, "Coulomb friction coefficient mu between spheres").non_negative();
  s.real("dem.wall_friction", "Coulomb friction with walls; default: dem.friction (walls[].friction overrides)")
      .non_negative()
      .optional();
  s.real("dem.time_step", "DEM time step, s; default: dem.time_step_fraction of the contact time")
      .positive()
      .optional();
  s.real("dem.time_step_fraction", 0.02, "time step as a fraction of the contact time t_c").range(1e-4, 0.2);
  s.real("dem.neighbour_skin", 0.1, "neighbour-list skin as a fraction of solids.diameter").range(0.0, 2.0);
  s.integer("dem.max_contacts", 32, "most contacts a sphere may have before the run stops").at_least(1);
  s.integer("dem.sort_interval", 1, "sort spheres by cell every N neighbour-list rebuilds; 0: never")
      .non_negative();
}

namespace {

void add_blocks(const Config& config, ParticleStore& particles, std::int32_t& next_clump) {
  const double d = config.real("solids.diameter");
  const double rho = config.real("solids.density");
  for (const Config& b : config.tables("solids.blocks")) {
    BlockSpec spec;
    const auto counts = b.reals("counts");
    for (int a = 0; a < 3; ++a) {
      if (counts[a] < 1.0 || counts[a] != std::floor(counts[a]) || counts[a] > 1e7)
        b.fail("counts", "three whole numbers >= 1, e.g. [21, 21, 10]");
      spec.counts[a] = static_cast<int>(counts[a]);
    }
    const double diameter = b.has("diameter") ? b.real("diameter") : d;
    const double spacing = b.has("spacing") ? b.real("spacing") : diameter;
    spec.origin = b.vec3("origin");
    spec.spacing = {spacing, spacing, spacing};
    spec.radius = 0.5 * diameter;
    spec.density = b.has("density") ? b.real("density") : rho;
    spec.velocity = b.vec3("velocity");
    spec.angular_velocity = b.vec3("angular_velocity");
    spec.fixed = b.boolean("fixed");
    spec.jitter = b.real("jitter");
    spec.seed = static_cast<std::uint64_t>(b.integer("seed"));
    if (spacing < diameter * (1.0 - 1e-9) && spec.jitter > 0.0)
      b.fail("jitter", "0 when spacing is below the diameter");
    if (b.boolean("clump")) spec.clump = next_clump++;
    add_block(particles, spec);
  }
}

void add_spheres(const Config& config, ParticleStore& particles, std::int32_t& next_clump) {
  const double d = config.real("solids.diameter");
  const double rho = config.real("solids.density");
  std::map<std::int64_t, std::int32_t> clump_of_number;
  for (const Config& s : config.tables("solids.spheres")) {
    SphereSpec sphere;
    sphere.position = s.vec3("position");
    sphere.velocity = s.vec3("velocity");
    sphere.angular_velocity = s.vec3("angular_velocity");
    sphere.radius = 0.5 * (s.has("diameter") ? s.real("diameter") : d);
    sphere.density = s.has("density") ? s.real("density") : rho;
    sphere.fixed = s.boolean("fixed");
    const std::int64_t number = s.integer("clump");
    if (number >= 0) {
      auto [it, added] = clump_of_number.try_emplace(number, next_clump);
      if (added) ++next_clump;
      sphere.clump = it->second;
    }
    particles.add(sphere);
  }
}

void check_inside(const Config& config, const ParticleStore& particles, const Domain& domain) {
  for (std::size_t i = 0; i < particles.owned(); ++i) {
    const Vec3& x = particles.position[i];
    bool outside = false;
    for (int a = 0; a < domain.dimension; ++a)
      if (!domain.periodic[a] && (x[a] - particles.radius[i] < domain.lo[a] || x[a] + particles.radius[i] > domain.hi[a]))
        outside = true;
    for (const auto& wall : domain.walls)
      if (wall.signed_distance(x) < particles.radius[i]) outside = true;
    if (outside) {
      const std::string key = config.tables("solids.blocks").empty() ? "solids.spheres" : "solids.blocks";
      config.fail(key, fmt::format("spheres inside the domain and clear of the walls; sphere {} at ({}, {}, {}) with "
                                   "radius {} is not",
                                   particles.id[i], x.x, x.y, x.z, particles.radius[i]));
    }
  }
}

}  // namespace

DemSetup setup_from_config(const Config& config, const Domain& domain) {
  DemSetup setup;
  std::int32_t next_clump = 0;
  add_blocks(config, setup.particles, next_clump);
  add_spheres(config, setup.particles, next_clump);
  check_inside(config, setup.particles, domain);

  // Reference pair for k_n from the collision time: two solids.diameter spheres.
  const double d = config.real("solids.diameter");
  const double reference_sphere = config.real("solids.density") * sphere_volume(0.5 * d);
  ContactInputs in;
  if (config.has("dem.kn")) in.kn = config.real("dem.kn");
  if (config.has("dem.collision_time")) in.collision_time = config.real("dem.collision_time");
  if (in.kn && in.collision_time) config.fail("dem.collision_time", "not given together with dem.kn (choose one)");
  if (!in.kn && !in.collision_time) config.fail("dem.kn", "a stiffness in N/m, or dem.collision_time in s");
  in.restitution = config.real("dem.restitution");
  in.gamma_n = config.real("dem.gamma_n");
  if (config.has("dem.kt")) in.kt = config.real("dem.kt");
  in.tangential_damping_ratio = config.real("dem.tangential_damping");
  in.reference_mass = 0.5 * reference_sphere;
  try {
    setup.model = make_contact_model(config.string("dem.normal_model"), config.string("dem.damping_model"),
                                     config.string("dem.tangential_model"), in);
  } catch (const InputError& e) {
    config.fail(config.string("dem.damping_model") == "viscous" ? "dem.gamma_n" : "dem.normal_model", e.what());
  }

  // The stiffest contact is between the two lightest spheres.
  double lightest = reference_sphere;
  for (double m : setup.particles.mass) lightest = std::min(lightest, m);
  ContactModel lightest_pair = setup.model;
  lightest_pair.reference_mass = 0.5 * lightest;
  setup.contact_time = lightest_pair.contact_time();

  SolverSettings& st = setup.settings;
  if (config.has("dem.time_step")) {
    st.time_step = config.real("dem.time_step");
    if (st.time_step > 0.2 * setup.contact_time)
      config.fail("dem.time_step", fmt::format("at most t_c / 5 = {:.4g} s (contact time t_c = {:.4g} s)",
                                               0.2 * setup.contact_time, setup.contact_time));
  } else {
    st.time_step = config.real("dem.time_step_fraction") * setup.contact_time;
  }
  st.skin = config.real("dem.neighbour_skin") * d;
  st.gravity = config.vec3("solids.gravity");
  st.t_damp = config.real("solids.t_damp");
  st.ambient_density = config.real("solids.ambient_density");
  st.friction = config.real("dem.friction");
  st.wall_friction = config.has("dem.wall_friction") ? config.real("dem.wall_friction") : st.friction;
  st.max_contacts = static_cast<std::size_t>(config.integer("dem.max_contacts"));
  st.sort_interval = static_cast<int>(config.integer("dem.sort_interval"));
  st.lanes = lane_widths_from_config(config).dem;
  return setup;
}

std::unique_ptr<DemSolver> make_solver(const Config& config, const Domain& domain) {
  DemSetup setup = setup_from_config(config, domain);
  return std::make_unique<DemSolver>(domain, std::move(setup.model), setup.settings, std::move(setup.particles));
}

}  // namespace laden::dem
