#include "memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "errors.hpp"

namespace laden::run {

namespace {

// Per-item costs: the growth of the peak resident set between two sizes of
// one case (GNU time's %M), rounded up, 2-core Zen 5, Release build:
// - DEM sphere: the 4410-sphere bed at 17,640 and 70,560 spheres: 573 B at
//   the start, 745 B once settled in contact;
// - SPH particle: the hydrostatic column at 3456, 27,648 and 93,312
//   particles: 818-832 B (its ghosts included);
// - FVM cell: the lid-driven cavity at 32^3 and 64^3 cells: 814 B;
// - a sphere's FVM coupling buffers (porosity mapping, drag samples): the
//   paper's FVM block (4410 spheres) against its single sphere: 1.15 kB.
// The base is the single-sphere FVM case's 7.8 MB.
constexpr double base_bytes = 8e6;
constexpr double bytes_per_fvm_coupled_sphere = 1200;
constexpr double bytes_per_sphere = 800;
constexpr double bytes_per_fluid_particle = 900;
constexpr double bytes_per_cell = 900;
constexpr double bytes_per_fluid_solid_pair = 32;  // stored fluid-major and solid-major

double box_volume(Vec3 lo, Vec3 hi, const Domain& domain) {
  double v = 1.0;
  for (int a = 0; a < domain.dimension; ++a) {
    const double l = std::min(hi[a], domain.hi[a]) - std::max(lo[a], domain.lo[a]);
    if (!(l > 0)) return 0.0;
    v *= l;
  }
  return v;
}

// The smallest diameter an insertion region can draw: an upper bound of the
// count a solid fraction asks for.
double smallest_insert_diameter(const Config& t, const Config& config) {
  const std::string& kind = t.string("distribution");
  if (kind == "discrete") {
    const auto d = t.reals("diameters");
    if (!d.empty()) return *std::min_element(d.begin(), d.end());
  }
  if (kind != "fixed" && t.has("d_min")) return t.real("d_min");
  if (t.has("diameter")) return t.real("diameter");
  if (t.has("mean")) return t.real("mean");
  return config.has("solids.diameter") ? config.real("solids.diameter") : 0.0;
}

double file_lines(const Config& f, const Config& config) {
  std::filesystem::path path = f.string("path");
  if (path.empty()) return 0;
  if (path.is_relative()) path = std::filesystem::path(config.source_name()).parent_path() / path;
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;  // the sphere reader names a missing file
  double lines = 0;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) lines += std::count(buffer, buffer + in.gcount(), '\n');
  return std::max(0.0, lines - 1);  // the header
}

double sphere_count(const Config& config, const Domain& domain, std::string& keys) {
  double n = 0;
  std::vector<std::string> drivers;
  const auto blocks = config.tables("solids.blocks");
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const auto c = blocks[k].reals("counts");
    double product = 1;
    for (double x : c) product *= std::max(0.0, x);
    n += product;
    drivers.push_back(fmt::format("solids.blocks[{}].counts", k));
  }
  if (const auto spheres = config.tables("solids.spheres"); !spheres.empty()) {
    n += double(spheres.size());
    drivers.emplace_back("solids.spheres");
  }
  const auto inserts = config.tables("solids.insert");
  for (std::size_t k = 0; k < inserts.size(); ++k) {
    const Config& t = inserts[k];
    if (t.has("count")) {
      n += double(t.integer("count"));
      drivers.push_back(fmt::format("solids.insert[{}].count", k));
    } else if (t.has("solid_fraction")) {
      const double d = smallest_insert_diameter(t, config);
      const double v = domain.dimension == 2 ? std::numbers::pi * d * d / 4 : std::numbers::pi * d * d * d / 6;
      if (d > 0) n += t.real("solid_fraction") * box_volume(t.vec3("lo"), t.vec3("hi"), domain) / v;
      drivers.push_back(fmt::format("solids.insert[{}].solid_fraction", k));
    }
  }
  const auto files = config.tables("solids.file");
  for (std::size_t k = 0; k < files.size(); ++k) {
    n += file_lines(files[k], config);
    drivers.push_back(fmt::format("solids.file[{}].path", k));
  }
  keys = fmt::format("{}", fmt::join(drivers, ", "));
  return n;
}

double fluid_particle_count(const Config& config, const Domain& domain, std::string& keys) {
  if (!config.has("sph.spacing")) return 0;
  const double dx = config.real("sph.spacing");
  const auto fills = config.tables("sph.fill");
  double n = 0;
  if (fills.empty()) {
    n = box_volume(domain.lo, domain.hi, domain) / std::pow(dx, domain.dimension);
    keys = "sph.spacing, domain.lo, domain.hi";
    return n;
  }
  for (const Config& f : fills) {
    const double s = f.real("spacing") > 0 ? f.real("spacing") : dx;
    n += box_volume(f.vec3("lo"), f.vec3("hi"), domain) / std::pow(s, domain.dimension);
  }
  keys = "sph.spacing, sph.fill[].lo, sph.fill[].hi";
  return n;
}

}  // namespace

double MemoryEstimate::total() const {
  double t = base_bytes;
  for (const auto& i : items) t += i.bytes();
  return t;
}

std::string byte_text(double bytes) {
  if (!std::isfinite(bytes)) return "an unbounded amount";
  const char* units[] = {"B", "kB", "MB", "GB", "TB"};
  int u = 0;
  while (bytes >= 1000 && u < 4) bytes /= 1000, ++u;
  if (bytes >= 1000) return fmt::format("{:.2g} {}", bytes, units[u]);
  return fmt::format("{:.3g} {}", bytes, units[u]);
}

std::string MemoryEstimate::text() const {
  std::string s = fmt::format("estimated memory {}", byte_text(total()));
  std::string parts;
  for (const auto& i : items) {
    if (i.count <= 0) continue;
    parts += fmt::format("{}{:.3g} {} ({}: {})", parts.empty() ? "" : "; ", i.count, i.what, i.keys,
                         byte_text(i.bytes()));
  }
  return parts.empty() ? s : s + ": " + parts;
}

MemoryEstimate estimate_memory(const Config& config, const Domain& domain) {
  MemoryEstimate e;
  e.base_bytes = base_bytes;
  MemoryItem spheres{"DEM spheres", 0, bytes_per_sphere, ""};
  spheres.count = sphere_count(config, domain, spheres.keys);
  e.items.push_back(spheres);
  const std::string& method = config.string("fluid.method");
  if (method == "sph") {
    MemoryItem fluid{"SPH particles", 0, bytes_per_fluid_particle, ""};
    fluid.count = fluid_particle_count(config, domain, fluid.keys);
    e.items.push_back(fluid);
    if (spheres.count > 0 && config.has("sph.smoothing_length") && config.has("sph.spacing")) {
      // Fluid particles within the kernel's support (2h) of each sphere.
      const double reach = 2.0 * config.real("sph.smoothing_length");
      const double dx = config.real("sph.spacing");
      const double per_sphere = domain.dimension == 2 ? std::numbers::pi * reach * reach / (dx * dx)
                                                      : 4.0 / 3.0 * std::numbers::pi * std::pow(reach / dx, 3);
      e.items.push_back({"fluid-solid pairs", spheres.count * per_sphere, bytes_per_fluid_solid_pair,
                         spheres.keys + ", sph.smoothing_length"});
    }
  } else if (method == "fvm") {
    // Without fvm.cells the grid's set-up says what is missing (InputError).
    const std::vector<double> given = config.has("fvm.cells") ? config.reals("fvm.cells") : std::vector<double>{};
    double cells = 1;
    for (double c : given) cells *= std::max(0.0, c);
    e.items.push_back({"FVM cells", given.empty() ? 0.0 : cells, bytes_per_cell, "fvm.cells"});
    e.items.push_back({"spheres' coupling buffers", spheres.count, bytes_per_fvm_coupled_sphere, spheres.keys});
  }
  return e;
}

std::optional<double> available_memory() {
  std::optional<double> limit;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string line; std::getline(meminfo, line);) {
    std::istringstream in(line);
    std::string key;
    double kib = 0;
    if (in >> key >> kib && key == "MemAvailable:") limit = kib * 1024.0;
  }
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string value;
  if (cgroup >> value && value != "max") {
    try {
      const double bytes = std::stod(value);
      limit = limit ? std::min(*limit, bytes) : bytes;
    } catch (const std::exception&) {
    }
  }
  return limit;
}

void refuse_when_too_big(const MemoryEstimate& estimate, const Config& config) {
  const double set_limit = config.real("case.memory_limit");
  const std::optional<double> limit = set_limit > 0 ? std::optional<double>(set_limit) : available_memory();
  if (!limit || estimate.total() <= *limit) return;
  const MemoryItem* largest = nullptr;
  for (const auto& i : estimate.items)
    if (!largest || i.bytes() > largest->bytes()) largest = &i;
  throw InputError(fmt::format(
      "{}, more than the {} {}; the largest part comes from {}: expected a smaller case, or case.memory_limit "
      "(bytes) to allow it",
      estimate.text(), byte_text(*limit),
      set_limit > 0 ? "of case.memory_limit" : "this machine has available", largest ? largest->keys : "the case"));
}

}  // namespace laden::run
