#include "dem_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "errors.hpp"
#include "hertz_collision.hpp"
#include "simd_choice.hpp"
#include "sphere_file.hpp"
#include "sphere_generators.hpp"
#include "sphere_insertion.hpp"

namespace laden::dem {

namespace {

// Material index of each sphere by id (ids follow creation order), from the
// [[materials]] names; an empty name is material 0 (dem.*).
struct MaterialNames {
  const MaterialTable* table = nullptr;  // null: no [[materials]]
  std::vector<std::uint16_t> by_id;
  std::uint16_t index_for(const Config& element) const {
    const std::string& name = element.string("material");
    std::size_t index = 0;
    if (!name.empty()) {
      if (!table) element.fail("material", "a name of [[materials]] (the case has none)");
      index = table->index_of(name);
      if (index < 2 || index == table->materials.size())
        element.fail("material", "one of the [[materials]] names");
    }
    return static_cast<std::uint16_t>(index);
  }
  void add(const Config& element, std::size_t count) { by_id.insert(by_id.end(), count, index_for(element)); }
};

void add_blocks(const Config& config, ParticleStore& particles, std::int32_t& next_clump, MaterialNames& names) {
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
    const std::size_t before = particles.owned();
    add_block(particles, spec);
    names.add(b, particles.owned() - before);
  }
}

void add_spheres(const Config& config, ParticleStore& particles, std::int32_t& next_clump, MaterialNames& names) {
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
    names.add(s, 1);
  }
}

// [[materials]] and [[material_pairs]] of a hertz case: material 0 is the
// spheres' dem.* material, 1 the walls' dem.wall_* one.
MaterialTable material_table(const Config& config, const ContactInputs& in) {
  MaterialTable table;
  const double friction = config.real("dem.friction"), restitution = config.real("dem.restitution");
  const double rolling = in.rolling_friction;
  table.materials.push_back({"dem", *in.youngs_modulus, *in.poisson_ratio, friction, restitution, rolling});
  table.materials.push_back({"dem walls", in.wall_youngs_modulus.value_or(*in.youngs_modulus),
                             in.wall_poisson_ratio.value_or(*in.poisson_ratio),
                             config.has("dem.wall_friction") ? config.real("dem.wall_friction") : friction,
                             restitution, rolling});
  for (const Config& m : config.tables("materials")) {
    MaterialSpec spec;
    spec.name = m.string("name");
    if (spec.name.empty() || table.index_of(spec.name) < table.materials.size())
      m.fail("name", "a name not empty and not used by another material (nor \"dem\", \"dem walls\")");
    spec.youngs_modulus = m.real("youngs_modulus");
    spec.poisson_ratio = m.real("poisson_ratio");
    if (!(spec.poisson_ratio > -1.0 && spec.poisson_ratio < 0.5)) m.fail("poisson_ratio", "a Poisson ratio in (-1, 0.5)");
    spec.friction = m.has("friction") ? m.real("friction") : friction;
    spec.restitution = m.has("restitution") ? m.real("restitution") : restitution;
    spec.rolling_friction = m.has("rolling_friction") ? m.real("rolling_friction") : rolling;
    table.materials.push_back(spec);
  }
  if (table.materials.size() > 60000) config.fail("materials", "fewer than 60000 materials");
  std::vector<MaterialPairSpec> pairs;
  for (const Config& pair : config.tables("material_pairs")) {
    const auto names = pair.strings("materials");
    MaterialPairSpec spec{names[0], names[1], pair.has("friction") ? pair.real("friction") : -1.0,
                          pair.has("restitution") ? pair.real("restitution") : -1.0,
                          pair.has("rolling_friction") ? pair.real("rolling_friction") : -1.0};
    for (const auto& name : names)
      if (table.index_of(name) == table.materials.size()) pair.fail("materials", "names of [[materials]]");
    pairs.push_back(spec);
  }
  try {
    build_pairs(table, pairs);
  } catch (const InputError& e) {
    config.fail("material_pairs", e.what());
  }
  return table;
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

// Spheres of [[solids.file]] tables, paths relative to the case file.
void add_files(const Config& config, ParticleStore& particles, const Domain& domain) {
  const std::filesystem::path case_folder = std::filesystem::path(config.source_name()).parent_path();
  std::size_t k = 0;
  for (const Config& f : config.tables("solids.file")) {
    const std::string& path = f.string("path");
    if (path.empty()) f.fail("path", "the path of a CSV file of spheres");
    const std::filesystem::path file = case_folder / path;  // an absolute path stays itself
    const double rho = f.has("density") ? f.real("density") : config.real("solids.density");
    for (const SphereSpec& s : read_sphere_file(file, file.string(), fmt::format("solids.file[{}].path", k), rho, domain))
      particles.add(s);
    ++k;
  }
}

std::string region_text(const InsertRegion& r) {
  return fmt::format("[{}, {}, {}] - [{}, {}, {}]", r.lo.x, r.lo.y, r.lo.z, r.hi.x, r.hi.y, r.hi.z);
}

// Attempts of static insertion per sphere before it counts as not fitting.
constexpr int insert_attempts_per_sphere = 5000;

// [[solids.insert]]: static ones placed now, pouring ones returned.
std::vector<PourSpec> add_inserts(const Config& config, ParticleStore& particles, const Domain& domain,
                                  MaterialNames& names) {
  std::vector<PourSpec> pours;
  for (const Config& t : config.tables("solids.insert")) {
    const InsertRegion region{t.vec3("lo"), t.vec3("hi")};
    if (domain.dimension != 3) t.fail("lo", "a 3-D case (case.dimension = 3) for [[solids.insert]]");
    const std::string domain_text = fmt::format("[{}, {}, {}] - [{}, {}, {}]", domain.lo.x, domain.lo.y,
                                                domain.lo.z, domain.hi.x, domain.hi.y, domain.hi.z);
    for (int a = 0; a < 3; ++a) {
      if (region.lo[a] < domain.lo[a]) t.fail("lo", "a corner inside the domain " + domain_text);
      if (region.hi[a] > domain.hi[a]) t.fail("hi", "a corner inside the domain " + domain_text);
      if (!(region.hi[a] > region.lo[a])) t.fail("hi", "a corner above lo along every axis");
    }
    SphereKind kind;
    kind.sizes = size_distribution_from_config(t, config.real("solids.diameter"));
    kind.density = t.has("density") ? t.real("density") : config.real("solids.density");
    kind.velocity = t.vec3("velocity");
    kind.material = names.index_for(t);
    for (int a = 0; a < 3; ++a) {
      const bool spans = domain.periodic[a] && region.lo[a] <= domain.lo[a] && region.hi[a] >= domain.hi[a];
      if (!spans && !(region.hi[a] - region.lo[a] > kind.sizes.largest()))
        t.fail("hi", fmt::format("a region {} wider than the largest diameter, {} m, along {}", region_text(region),
                                 kind.sizes.largest(), "xyz"[a]));
    }
    const auto seed = static_cast<std::uint64_t>(t.integer("seed"));

    if (t.has("rate")) {
      if (config.string("fluid.method") != "none")
        t.fail("rate", "no pouring in a case with a fluid (pouring runs with fluid.method = \"none\"; the fluid "
                       "couplings keep one record per sphere of the start); insert with count or solid_fraction, or "
                       "pour in a DEM-only run and start the coupled run from its spheres_final.csv");
      if (t.has("solid_fraction")) t.fail("solid_fraction", "no solid_fraction with rate (count caps a pour)");
      PourSpec pour;
      pour.region = region;
      pour.kind = kind;
      pour.seed = seed;
      pour.rate = t.real("rate");
      pour.start = t.real("start");
      if (t.has("stop")) pour.stop = t.real("stop");
      if (!(pour.stop > pour.start)) t.fail("stop", fmt::format("a time after start = {} s", pour.start));
      if (t.has("count")) pour.total = static_cast<std::uint64_t>(t.integer("count"));
      pours.push_back(pour);
      continue;
    }
    for (const char* key : {"start", "stop"})
      if (t.has(key)) t.fail(key, fmt::format("no '{}' without rate (it times a pour)", key));
    if (t.has("count") == t.has("solid_fraction"))
      t.fail("count", "either count or solid_fraction (one of them), or rate to pour");
    const std::string key = t.has("count") ? "count" : "solid_fraction";
    const double limit = rsa_jamming_fraction;
    const std::string jamming = fmt::format(
        "random sequential addition jams near a solid fraction of {} (0.3841 for equal spheres, Torquato, Uche and "
        "Stillinger 2006), lower in a small region with walls; a denser bed comes from settling under gravity or "
        "compression (insert loosely, then let it settle, and start from its spheres_final.csv)",
        limit);
    if (t.has("solid_fraction") && t.real("solid_fraction") > limit)
      t.fail("solid_fraction", fmt::format("at most {} in the region {}: {}", limit, region_text(region), jamming));
    RandomStream random(seed);
    std::vector<double> diameters;
    if (t.has("count"))
      for (std::int64_t n = 0; n < t.integer("count"); ++n) diameters.push_back(kind.sizes.sample(random));
    else
      diameters = diameters_for_fraction(kind.sizes, t.real("solid_fraction"), region, random);
    double asked_volume = 0.0;
    for (double d : diameters) asked_volume += sphere_volume(0.5 * d);
    const double asked_fraction = asked_volume / region.volume();
    if (asked_fraction > limit)
      t.fail(key, fmt::format("at most a solid fraction of {} in the region {}: {} spheres there are a solid fraction "
                              "of {:.4g}; {}",
                              limit, region_text(region), diameters.size(), asked_fraction, jamming));
    const InsertOutcome outcome =
        insert_spheres(particles, domain, region, kind, diameters, random, insert_attempts_per_sphere);
    names.by_id.resize(particles.owned(), kind.material);
    if (outcome.placed < outcome.asked)
      t.fail(key, fmt::format("spheres that fit the region {}: {} spheres asked (solid fraction {:.4g}), {} fitted "
                              "(solid fraction {:.4g}) before the next found no place in {} random tries, clear of "
                              "the walls and the spheres already there; {}",
                              region_text(region), outcome.asked, asked_fraction, outcome.placed,
                              outcome.placed_volume / region.volume(), insert_attempts_per_sphere, jamming));
  }
  return pours;
}

}  // namespace

bool case_has_spheres(const Config& config) {
  for (const char* generator : {"solids.blocks", "solids.spheres", "solids.insert", "solids.file"})
    if (!config.tables(generator).empty()) return true;
  return false;
}

DemSetup setup_from_config(const Config& config, const Domain& domain) {
  DemSetup setup;
  std::int32_t next_clump = 0;
  const bool hertz = config.string("dem.normal_model") == "hertz";
  const bool with_materials = !config.tables("materials").empty();
  if (with_materials && !hertz)
    config.fail("dem.normal_model", "\"hertz\" when the case has [[materials]] (they give Hertz moduli)");
  if (!config.tables("material_pairs").empty() && !with_materials)
    config.fail("material_pairs", "[[materials]] to refer to");

  // Reference pair for k_n from the collision time: two solids.diameter spheres.
  const double d = config.real("solids.diameter");
  const double reference_sphere = config.real("solids.density") * sphere_volume(0.5 * d);
  ContactInputs in;
  if (config.has("dem.kn")) in.kn = config.real("dem.kn");
  if (config.has("dem.collision_time")) in.collision_time = config.real("dem.collision_time");
  if (hertz) {
    if (in.kn) config.fail("dem.kn", "no dem.kn with dem.normal_model = \"hertz\" (give dem.youngs_modulus)");
    if (in.collision_time)
      config.fail("dem.collision_time", "no dem.collision_time with dem.normal_model = \"hertz\" (the contact time "
                                        "follows from dem.youngs_modulus and dem.impact_velocity)");
    if (!config.has("dem.youngs_modulus"))
      config.fail("dem.youngs_modulus", "Young's modulus E > 0 in Pa (needed by dem.normal_model = \"hertz\")");
    if (!config.has("dem.poisson_ratio"))
      config.fail("dem.poisson_ratio", "Poisson's ratio in (-1, 0.5) (needed by dem.normal_model = \"hertz\")");
    for (const char* key : {"dem.poisson_ratio", "dem.wall_poisson_ratio"})
      if (config.has(key) && !(config.real(key) > -1.0 && config.real(key) < 0.5))
        config.fail(key, "a Poisson ratio in (-1, 0.5)");
    in.youngs_modulus = config.real("dem.youngs_modulus");
    in.poisson_ratio = config.real("dem.poisson_ratio");
    if (config.has("dem.wall_youngs_modulus")) in.wall_youngs_modulus = config.real("dem.wall_youngs_modulus");
    if (config.has("dem.wall_poisson_ratio")) in.wall_poisson_ratio = config.real("dem.wall_poisson_ratio");
    if (config.string("dem.damping_model") == "viscous")
      config.fail("dem.damping_model", "\"restitution\" or \"none\" with dem.normal_model = \"hertz\"");
    if (config.string("dem.tangential_model") == "linear_coulomb")
      config.fail("dem.tangential_model", "\"mindlin\" or \"frictionless\" with dem.normal_model = \"hertz\"");
    if (config.string("dem.damping_model") == "restitution" && config.real("dem.restitution") < 0.01)
      config.fail("dem.restitution", "at least 0.01 with dem.normal_model = \"hertz\"");
  } else {
    if (in.kn && in.collision_time) config.fail("dem.collision_time", "not given together with dem.kn (choose one)");
    if (!in.kn && !in.collision_time) config.fail("dem.kn", "a stiffness in N/m, or dem.collision_time in s");
    if (config.string("dem.tangential_model") == "mindlin")
      config.fail("dem.tangential_model", "\"linear_coulomb\" or \"frictionless\" with dem.normal_model = \"linear\" "
                                          "(\"mindlin\" needs \"hertz\")");
  }
  in.impact_velocity = config.real("dem.impact_velocity");
  in.rolling_model = config.string("dem.rolling_model");
  in.rolling_friction = config.real("dem.rolling_friction");
  in.rolling_damping = config.real("dem.rolling_damping");
  // With [[materials]], one of them (or a pair) may give the only mu_r > 0.
  bool material_rolling = false;
  for (const char* list : {"materials", "material_pairs"})
    for (const Config& m : config.tables(list))
      if (m.has("rolling_friction") && m.real("rolling_friction") > 0.0) material_rolling = true;
  if (in.rolling_model != "none" && !(in.rolling_friction > 0.0) && !(with_materials && material_rolling))
    config.fail("dem.rolling_friction", "a rolling friction coefficient > 0 with dem.rolling_model = \"" +
                                            in.rolling_model + "\" (or materials[].rolling_friction)");
  in.restitution = config.real("dem.restitution");
  in.gamma_n = config.real("dem.gamma_n");
  if (config.has("dem.kt")) in.kt = config.real("dem.kt");
  in.tangential_damping_ratio = config.real("dem.tangential_damping");
  in.reference_mass = 0.5 * reference_sphere;
  in.reference_radius = 0.25 * d;
  try {
    setup.model = make_contact_model(config.string("dem.normal_model"), config.string("dem.damping_model"),
                                     config.string("dem.tangential_model"), in);
  } catch (const InputError& e) {
    config.fail(config.string("dem.damping_model") == "viscous" ? "dem.gamma_n" : "dem.normal_model", e.what());
  }

  MaterialTable table;
  if (with_materials) table = material_table(config, in);
  MaterialNames names{with_materials ? &table : nullptr, {}};
  add_blocks(config, setup.particles, next_clump, names);
  add_spheres(config, setup.particles, next_clump, names);
  check_inside(config, setup.particles, domain);
  add_files(config, setup.particles, domain);
  names.by_id.resize(setup.particles.owned(), 0);  // spheres from files take the dem.* material
  setup.pours = add_inserts(config, setup.particles, domain, names);
  if (with_materials) {
    for (const auto& wall : domain.walls) {
      std::size_t index = 1;
      if (!wall.material.empty()) {
        index = table.index_of(wall.material);
        if (index < 2 || index == table.materials.size())
          config.fail("walls", fmt::format("wall {} names material \"{}\"; expected one of the [[materials]] names",
                                           wall.name, wall.material));
      }
      table.wall_material.push_back(static_cast<std::uint16_t>(index));
    }
    table.sphere_material = std::move(names.by_id);
    setup.model.materials = std::move(table);
    setup.model.rolling.per_material = setup.model.rolling_name != "none";
  } else {
    for (const auto& wall : domain.walls)
      if (!wall.material.empty())
        config.fail("walls", fmt::format("wall {} names material \"{}\"; expected [[materials]] (hertz)", wall.name,
                                         wall.material));
  }

  // The stiffest contact is between the two lightest spheres (for Hertz, also
  // the lightest sphere against a wall).
  double lightest = reference_sphere, lightest_radius = 0.5 * d;
  for (std::size_t i = 0; i < setup.particles.owned(); ++i)
    if (setup.particles.mass[i] < lightest) lightest = setup.particles.mass[i], lightest_radius = setup.particles.radius[i];
  for (const PourSpec& pour : setup.pours) {
    const double r = 0.5 * pour.kind.sizes.smallest(), m = pour.kind.density * sphere_volume(r);
    if (m < lightest) lightest = m, lightest_radius = r;
  }
  ContactModel lightest_pair = setup.model;
  lightest_pair.reference_mass = 0.5 * lightest;
  lightest_pair.reference_radius = 0.5 * lightest_radius;
  setup.contact_time = lightest_pair.contact_time();
  if (setup.model.hertz() && !domain.walls.empty())
    setup.contact_time = std::min(setup.contact_time, setup.model.wall_contact_time(lightest, lightest_radius));
  if (const auto* h = std::get_if<HertzNormal>(&setup.model.normal); h && with_materials) {
    // Every material pair, for the lightest pair and the lightest sphere at a wall (bounds the shortest contact).
    const MaterialTable& t = setup.model.materials;
    for (const auto& m : t.pairs) {
      HertzNormal pair = *h;
      pair.duration = hertz_collision(m.damping).duration;
      setup.contact_time = std::min({setup.contact_time, pair.contact_time(m.e_star, 0.5 * lightest_radius, 0.5 * lightest),
                                     pair.contact_time(m.e_star, lightest_radius, lightest)});
    }
  }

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

std::unique_ptr<DemSolver> make_solver(const Config& config, const Domain& domain,
                                       std::optional<Decomposition> decomposition) {
  DemSetup setup = setup_from_config(config, domain);
  auto solver = std::make_unique<DemSolver>(domain, std::move(setup.model), setup.settings, std::move(setup.particles),
                                            std::move(decomposition));
  if (!setup.pours.empty()) solver->set_inserter(SphereInserter(std::move(setup.pours), domain));
  return solver;
}

}  // namespace laden::dem
