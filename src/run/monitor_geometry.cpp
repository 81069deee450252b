#include "monitor_geometry.hpp"

#include <fmt/format.h>

namespace laden::run {

namespace {

std::string domain_text(const Domain& d) {
  std::string s;
  for (int a = 0; a < d.dimension; ++a)
    s += fmt::format("{}{} in [{}, {}]", a ? ", " : "", axis_name(a), d.lo[a], d.hi[a]);
  return s;
}

bool inside(const Vec3& x, const Domain& d) {
  for (int a = 0; a < d.dimension; ++a)
    if (!(x[a] >= d.lo[a] && x[a] <= d.hi[a])) return false;
  return true;
}

}  // namespace

void require_key(const Config& table, const std::string& key, const std::string& expected) {
  if (!table.has(key)) table.fail(key, expected);
}

std::string axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

int plane_axis(const Config& table, const std::string& key, const Domain& domain) {
  const std::string expected = domain.dimension == 2 ? "\"x\" or \"y\" (a 2D case)" : "one of \"x\", \"y\", \"z\"";
  require_key(table, key, expected);
  const std::string& name = table.string(key);
  for (int a = 0; a < domain.dimension; ++a)
    if (name == axis_name(a)) return a;
  table.fail(key, expected);
}

double level_inside(const Config& table, const std::string& key, int axis, const Domain& domain) {
  const std::string expected =
      fmt::format("a coordinate along {} inside the domain, in [{}, {}]", axis_name(axis), domain.lo[axis],
                  domain.hi[axis]);
  require_key(table, key, expected);
  const double level = table.real(key);
  if (!(level >= domain.lo[axis] && level <= domain.hi[axis])) table.fail(key, expected);
  return level;
}

void check_point_inside(const Config& table, const std::string& key, const Vec3& point, const Domain& domain,
                        const std::string& which) {
  if (!inside(point, domain))
    table.fail(key, fmt::format("points inside the domain ({}); {} ({}, {}, {}) is outside", domain_text(domain),
                                which, point.x, point.y, point.z));
}

std::pair<Vec3, Vec3> box_inside(const Config& table, const Domain& domain) {
  const std::string expected = fmt::format("a corner [x, y, z] of a box inside the domain ({})", domain_text(domain));
  require_key(table, "lo", "the lower " + expected.substr(2));
  require_key(table, "hi", "the upper " + expected.substr(2));
  const Vec3 lo = table.vec3("lo"), hi = table.vec3("hi");
  if (!inside(lo, domain)) table.fail("lo", "the lower " + expected.substr(2));
  if (!inside(hi, domain)) table.fail("hi", "the upper " + expected.substr(2));
  for (int a = 0; a < domain.dimension; ++a)
    if (!(hi[a] > lo[a]))
      table.fail("hi", fmt::format("an upper corner above lo = ({}, {}, {}) on every axis", lo.x, lo.y, lo.z));
  return {lo, hi};
}

}  // namespace laden::run
