// Statistics of hand-made sets of spheres, computed here by hand: count,
// centre of mass, extremes, kinetic energy, bed top, the volume-fraction
// level and the bed surface from the solids-fraction profile; and the id ranges of [[solids.blocks]] against the DEM's own setup.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "dem_setup.hpp"
#include "monitor_kinds.hpp"
#include "monitor_solids_statistics.hpp"
#include "monitor_test_support.hpp"

namespace laden::run {
namespace {

using testing::monitor_case;

double mass_of(double density, double r) { return density * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

dem::ParticleStore three_spheres() {
  dem::ParticleStore store;
  dem::SphereSpec a;
  a.position = {0.1, 0.1, 0.1};
  a.radius = 0.05;
  a.density = 1000.0;
  a.velocity = {1.0, 0.0, 0.0};
  a.angular_velocity = {0.0, 0.0, 2.0};
  dem::SphereSpec b;
  b.position = {0.3, 0.1, 0.2};
  b.radius = 0.05;
  b.density = 2000.0;
  b.velocity = {0.0, 1.0, -1.0};
  dem::SphereSpec c;
  c.position = {0.5, 0.5, 0.5};
  c.radius = 0.1;
  c.density = 1000.0;
  c.clump = 0;
  store.add(a);
  store.add(b);
  store.add(c);
  return store;
}

TEST(MonitorSolids, StatisticsOfAllSpheres) {
  const auto store = three_spheres();
  const double ma = mass_of(1000, 0.05), mb = mass_of(2000, 0.05), mc = mass_of(1000, 0.1);
  const auto s = solids_statistics(store, SphereSelection::all(), BedDirection{2, 1.0}, std::nullopt);
  EXPECT_EQ(s.count, 3u);
  const double M = ma + mb + mc;
  EXPECT_NEAR(s.mean_position.x, (0.1 * ma + 0.3 * mb + 0.5 * mc) / M, 1e-15);
  EXPECT_NEAR(s.mean_position.z, (0.1 * ma + 0.2 * mb + 0.5 * mc) / M, 1e-15);
  EXPECT_NEAR(s.mean_velocity.x, ma / M, 1e-15);
  EXPECT_NEAR(s.mean_velocity.z, -mb / M, 1e-15);
  EXPECT_EQ(s.min_position, Vec3(0.1, 0.1, 0.1));
  EXPECT_EQ(s.max_position, Vec3(0.5, 0.5, 0.5));
  EXPECT_EQ(s.min_velocity, Vec3(0.0, 0.0, -1.0));
  EXPECT_EQ(s.max_velocity, Vec3(1.0, 1.0, 0.0));
  EXPECT_NEAR(s.translational_energy, 0.5 * ma * 1.0 + 0.5 * mb * 2.0, 1e-15);
  EXPECT_NEAR(s.rotational_energy, 0.5 * (0.4 * ma * 0.05 * 0.05) * 4.0, 1e-18);
  EXPECT_DOUBLE_EQ(s.top, 0.6);
  EXPECT_TRUE(std::isnan(s.level));
  // Downwards the top is the lowest surface.
  EXPECT_DOUBLE_EQ(solids_statistics(store, SphereSelection::all(), BedDirection{2, -1.0}, std::nullopt).top, 0.05);
  EXPECT_NEAR(solids_kinetic_energy(store), s.translational_energy + s.rotational_energy, 1e-15);
}

TEST(MonitorSolids, SelectionsByIdClumpAndBox) {
  const auto store = three_spheres();
  const BedDirection up{2, 1.0};
  const auto b = solids_statistics(store, SphereSelection::ids({1, 1}), up, std::nullopt);
  EXPECT_EQ(b.count, 1u);
  EXPECT_EQ(b.mean_position, Vec3(0.3, 0.1, 0.2));
  const auto c = solids_statistics(store, SphereSelection::clump(0), up, std::nullopt);
  EXPECT_EQ(c.count, 1u);
  EXPECT_DOUBLE_EQ(c.top, 0.6);
  const auto box = solids_statistics(store, SphereSelection::box({0, 0, 0}, {0.35, 0.35, 0.35}, 3), up, std::nullopt);
  EXPECT_EQ(box.count, 2u);
  EXPECT_DOUBLE_EQ(box.top, 0.25);
  const auto none = solids_statistics(store, SphereSelection::ids({7, 9}), up, 0.5);
  EXPECT_EQ(none.count, 0u);
  EXPECT_TRUE(std::isnan(none.mean_position.x));
  EXPECT_TRUE(std::isnan(none.level));
  EXPECT_EQ(none.translational_energy, 0.0);
}

TEST(MonitorSolids, VolumeFractionLevelSlicesSpheres) {
  // Two touching spheres of radius r stacked along the axis: [0, 2r] and [2r, 4r].
  const double r = 0.01;
  const std::vector<double> centres = {r, 3 * r}, radii = {r, r};
  EXPECT_NEAR(volume_fraction_level(centres, radii, 0.5), 2 * r, 1e-14);
  EXPECT_NEAR(volume_fraction_level(centres, radii, 0.25), r, 1e-14);  // half the lower sphere
  // The cap of height r/2 holds pi (r/2)^2 (3r - r/2) / 3 = 5 pi r^3 / 24 of 8 pi r^3 / 3: 5/64.
  EXPECT_NEAR(volume_fraction_level(centres, radii, 5.0 / 64.0), 0.5 * r, 1e-14);
  EXPECT_NEAR(volume_fraction_level(centres, radii, 1.0), 4 * r, 1e-14);
  // Through the monitor: fraction with the default direction, against solids.gravity.
  const Config config = monitor_case(
      "none",
      "[solids]\ngravity = [0, 0, -9.81]\n[[solids.spheres]]\nposition = [0.5, 0.5, 0.01]\n"
      "[[monitors]]\nname = \"bed\"\nkind = \"solids\"\nfraction = 0.25\n");
  const Domain domain = domain_from_config(config);
  const auto monitor = make_monitor(config.tables("monitors")[0], MonitorContext{config, domain, "none", true});
  dem::ParticleStore store;
  for (double z : centres) {
    dem::SphereSpec s;
    s.position = {0.5, 0.5, z};
    s.radius = r;
    s.density = 1000.0;
    store.add(s);
  }
  const auto columns = monitor->columns();
  const auto values = monitor->measure(nullptr, &store);
  ASSERT_EQ(columns.back(), "level");
  EXPECT_NEAR(values.back(), r, 1e-14);
  EXPECT_EQ(columns[columns.size() - 2], "top");
  EXPECT_DOUBLE_EQ(values[values.size() - 2], 4 * r);
}

// Layers of n equal spheres (radius r) stacked in line: centres at r, 3r, ...,
// (2L - 1) r. A slab one diameter thick holds exactly one layer's volume V_l
// wherever it lies inside the stack, which is the bulk 0.5 V / (q75 - q25)
// times 2r (q25 = 2L r / 4, q75 = 3 (2L r) / 4 for whole layers, L = 4); above
// (2L - 1) r it holds the top layer's part above q - r, which is half of V_l
// at q - r = (2L - 1) r: the surface is the top of the stack, 2L r.
std::vector<double> stacked_layers(int layers, int per_layer, double r) {
  std::vector<double> centres;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < per_layer; ++j) centres.push_back((2 * k + 1) * r);
  return centres;
}

TEST(MonitorSolids, BedSurfaceIsTheTopOfAStackedBed) {
  const double r = 0.001;
  for (int per_layer : {1, 9, 100}) {
    const auto centres = stacked_layers(4, per_layer, r);
    const std::vector<double> radii(centres.size(), r);
    EXPECT_NEAR(bed_surface_level(centres, radii), 8 * r, 1e-6 * r) << per_layer;
  }
}

TEST(MonitorSolids, OnePerchedSphereHardlyMovesTheBedSurface) {
  // 100 per layer and one more sphere resting on the top (centre 9r): the top
  // moves by a diameter, to 10 r. The surface moves by delta where the slab
  // [q - r, q + r] at q = 8r + delta holds half the bulk again (to first order
  // in delta, the cross-section at a layer's mid-plane being pi r^2 a sphere):
  // 100 (V_s / 2 - pi r^2 delta) + (V_s / 2 + pi r^2 delta) = 50 V_s (1 + e),
  // e the bulk's relative shift (401 spheres; q25 and q75 move into the caps
  // of the next layers), |e| < 1 %: delta = (0.5 - 50 e) V_s / (99 pi r^2),
  // between 0 and (4/3) r / 99 = r / 74. So 0 < delta < r / 50.
  const double r = 0.001;
  auto centres = stacked_layers(4, 100, r);
  centres.push_back(9 * r);
  const std::vector<double> radii(centres.size(), r);
  const double surface = bed_surface_level(centres, radii);
  EXPECT_GT(surface, 8 * r);
  EXPECT_LT(surface, 8 * r + r / 50.0);
  EXPECT_NEAR(volume_fraction_level(centres, radii, 1.0), 10 * r, 1e-14);
  // Through the monitor, downwards (axis -z): levels are coordinates, the surface is the stack's bottom.
  const Config config = monitor_case(
      "none", "[[monitors]]\nname = \"bed\"\nkind = \"solids\"\naxis = \"-z\"\nsurface = true\n");
  const Domain domain = domain_from_config(config);
  const auto monitor = make_monitor(config.tables("monitors")[0], MonitorContext{config, domain, "none", true});
  dem::ParticleStore store;
  for (double z : stacked_layers(4, 9, r)) {
    dem::SphereSpec s;
    s.position = {0.5, 0.5, 0.5 + z};
    s.radius = r;
    s.density = 1000.0;
    store.add(s);
  }
  const auto columns = monitor->columns();
  ASSERT_EQ(columns.back(), "surface");
  EXPECT_NEAR(monitor->measure(nullptr, &store).back(), 0.5, 1e-6 * r);
  EXPECT_TRUE(std::isnan(solids_statistics(store, SphereSelection::ids({50, 60}), BedDirection{2, 1.0}, std::nullopt,
                                           true)
                             .surface));
}

TEST(MonitorSolids, BlockIdRangesMatchTheDemSetup) {
  const Config config = monitor_case(
      "none",
      "[dem]\nkn = 1000.0\n"
      "[[solids.blocks]]\norigin = [0.1, 0.1, 0.1]\ncounts = [2, 3, 1]\nspacing = 0.01\n"
      "[[solids.blocks]]\norigin = [0.5, 0.5, 0.5]\ncounts = [1, 1, 4]\nspacing = 0.01\nclump = true\n"
      "[[solids.spheres]]\nposition = [0.8, 0.8, 0.8]\nclump = 5\n"
      "[[solids.spheres]]\nposition = [0.8, 0.8, 1.0]\nclump = 5\n");
  const auto ranges = block_id_ranges(config);
  ASSERT_EQ(ranges.size(), 2u);
  EXPECT_EQ(ranges[0].first, 0);
  EXPECT_EQ(ranges[0].last, 5);
  EXPECT_EQ(ranges[1].first, 6);
  EXPECT_EQ(ranges[1].last, 9);
  EXPECT_EQ(sphere_count(config), 12);
  EXPECT_EQ(clump_count(config), 2);
  // The DEM's own store: ids 6..9 are the second block (x = y = 0.5), clump 0;
  // the spheres with clump number 5 are clump 1.
  const Domain domain = domain_from_config(config);
  const auto setup = dem::setup_from_config(config, domain);
  ASSERT_EQ(setup.particles.owned(), 12u);
  for (std::size_t i = 0; i < setup.particles.owned(); ++i) {
    const bool second_block = setup.particles.id[i] >= 6 && setup.particles.id[i] <= 9;
    EXPECT_EQ(second_block, setup.particles.position[i].x == 0.5) << i;
    EXPECT_EQ(second_block, setup.particles.clump[i] == 0) << i;
    if (setup.particles.id[i] >= 10) {
      EXPECT_EQ(setup.particles.clump[i], 1);
    }
  }
}

}  // namespace
}  // namespace laden::run
