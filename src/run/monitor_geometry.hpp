// Geometry keys of the monitors, read and checked against the domain: every
// problem is an InputError naming monitors[i].<key>, its value and what was
// expected. In a 2D case the z coordinate of points and boxes is not checked
// (the fluid lies in the x-y plane at the z of its fill boxes).
#pragma once
#include <string>
#include <utility>

#include "config.hpp"
#include "domain.hpp"

namespace laden::run {

// Fails with `expected` when the key is not given.
void require_key(const Config& table, const std::string& key, const std::string& expected);

// "x", "y" or "z" as 0, 1, 2; an axis of the case's dimension.
int plane_axis(const Config& table, const std::string& key, const Domain& domain);
std::string axis_name(int axis);

// A coordinate along the axis inside [domain.lo, domain.hi].
double level_inside(const Config& table, const std::string& key, int axis, const Domain& domain);

// Checks a point of table[key] (a vec3 key or element `index` of a list) is in the domain.
void check_point_inside(const Config& table, const std::string& key, const Vec3& point, const Domain& domain,
                        const std::string& which);

// lo and hi: lo < hi on each axis, the box inside the domain.
std::pair<Vec3, Vec3> box_inside(const Config& table, const Domain& domain);

}  // namespace laden::run
