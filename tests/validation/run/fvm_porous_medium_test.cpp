// Uniform porous medium with fixed eps and Di Felice drag (issue 5): the
// steady mean velocity of cases/fvm/porous_medium.toml against the force
// balance (1 - eps) / V_sphere * F_D(u) = eps rho_f g, within 0.5%. Also a
// restart from a checkpoint reproduces the uninterrupted run bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "case_keys.hpp"
#include "checkpoint.hpp"
#include "domain.hpp"
#include "program.hpp"
#include "fvm_simulation.hpp"

namespace laden::run {
namespace {

// The program's own schema, as `laden run` validates cases.
Schema fvm_schema() { return full_schema(); }

// Written out from eq:DiFelice, eq:DiFelice_DragCoef, eq:DeFelice_ksi.
double di_felice_force(double u, double d, double eps, double rho, double mu) {
  const double Re = eps * u * d * rho / mu;
  const double Cd = std::pow(0.63 + 4.8 / std::sqrt(Re), 2);
  const double chi = 3.7 - 0.65 * std::exp(-std::pow(1.5 - std::log10(Re), 2) / 2);
  return 0.125 * Cd * rho * std::numbers::pi * d * d * u * u * std::pow(eps, 2 - chi);
}

double analytic_velocity(double d, double eps, double rho, double mu, double g) {
  const double spheres_per_volume = (1 - eps) / (std::numbers::pi / 6 * d * d * d);
  double lo = 1e-9, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (spheres_per_volume * di_felice_force(mid, d, eps, rho, mu) > eps * rho * g ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

const std::string case_file = std::string(LADEN_SOURCE_DIR) + "/cases/fvm/porous_medium.toml";

TEST(FvmPorousMedium, SteadyVelocityMatchesTheForceBalance) {
  const Schema schema = fvm_schema();
  const Config config = Config::load(case_file, {}, schema);
  const Domain domain = domain_from_config(config);
  io::OutputDir out(std::filesystem::temp_directory_path() / "laden_fvm_porous_medium");
  auto sim = make_fvm_simulation(config, domain, out);
  while (sim->time() < sim->end_time()) sim->advance();
  nlohmann::json results;
  sim->finish(out, results);
  const double u = -results["porous_zone"]["mean_velocity"][2].get<double>();
  const double expected = analytic_velocity(0.004, 0.779, 1000.0, 1e-3, 9.81);
  std::printf("porous medium: u = %.6f m/s, analytic %.6f m/s, error %.3e, %llu steps, max continuity %.2e\n", u,
              expected, u / expected - 1.0, static_cast<unsigned long long>(sim->step_count()),
              results["max_continuity_residual"].get<double>());
  EXPECT_NEAR(u / expected, 1.0, 0.005);
  EXPECT_NEAR(results["porous_zone"]["mean_velocity"][0].get<double>(), 0.0, 1e-9);
  // Superficial velocity over the container = eps u.
  EXPECT_NEAR(-results["mean_velocity"][2].get<double>(), 0.779 * u, 1e-9);
}

TEST(FvmPorousMedium, RestartIsBitExact) {
  const Schema schema = fvm_schema();
  const Config config = Config::load(case_file, {"case.end_time=0.2", "fvm.porous_zone.lo=[0.0, 0.0, 0.03]",
                                                 "fvm.porous_zone.hi=[0.048, 0.048, 0.06]"},
                                     schema);
  const Domain domain = domain_from_config(config);
  const auto dir = std::filesystem::temp_directory_path() / "laden_fvm_restart";
  io::OutputDir out(dir);
  std::filesystem::create_directories(dir);
  auto reference = make_fvm_simulation(config, domain, out);
  for (int s = 0; s < 10; ++s) reference->advance();
  {
    io::CheckpointWriter writer(dir / "fvm.chk");
    reference->save(writer);
    writer.commit();
  }
  for (int s = 0; s < 10; ++s) reference->advance();
  auto resumed = make_fvm_simulation(config, domain, out);
  {
    io::CheckpointReader reader(dir / "fvm.chk");
    resumed->load(reader);
  }
  EXPECT_EQ(resumed->step_count(), 10u);
  for (int s = 0; s < 10; ++s) resumed->advance();
  EXPECT_EQ(resumed->time(), reference->time());
  const auto a = reference->series_values(), b = resumed->series_values();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << "series column " << i;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace laden::run
