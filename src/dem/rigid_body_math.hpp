// Small rigid-body algebra for clumps: unit quaternions (body -> space
// rotation), 3x3 matrices and the principal axes of a symmetric inertia tensor.
#pragma once
#include <array>
#include <cmath>

#include "vec3.hpp"

namespace laden::dem {

struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

inline Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline Quaternion normalized(const Quaternion& q) {
  const double s = 1.0 / std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}

// Rotation by the angle |omega| dt about omega: exp(omega dt / 2) as a quaternion.
inline Quaternion rotation_quaternion(const Vec3& omega, double dt) {
  const double rate = norm(omega);
  const double half = 0.5 * rate * dt;
  if (half < 1e-12) return normalized({1.0, 0.5 * omega.x * dt, 0.5 * omega.y * dt, 0.5 * omega.z * dt});
  const double s = std::sin(half) / rate;
  return {std::cos(half), omega.x * s, omega.y * s, omega.z * s};
}

struct Mat3 {
  std::array<std::array<double, 3>, 3> a{};
  Vec3 operator*(const Vec3& v) const {
    return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z, a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
            a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
  }
  Vec3 transposed_times(const Vec3& v) const {
    return {a[0][0] * v.x + a[1][0] * v.y + a[2][0] * v.z, a[0][1] * v.x + a[1][1] * v.y + a[2][1] * v.z,
            a[0][2] * v.x + a[1][2] * v.y + a[2][2] * v.z};
  }
  Vec3 column(int c) const { return {a[0][c], a[1][c], a[2][c]}; }
};

inline Mat3 rotation_matrix(const Quaternion& q) {
  Mat3 r;
  const double w = q.w, x = q.x, y = q.y, z = q.z;
  r.a = {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  return r;
}

// Quaternion of a proper rotation matrix (Shepperd's method).
inline Quaternion quaternion_from_matrix(const Mat3& m) {
  const auto& a = m.a;
  const double trace = a[0][0] + a[1][1] + a[2][2];
  Quaternion q;
  if (trace > 0.0) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    q = {0.25 * s, (a[2][1] - a[1][2]) / s, (a[0][2] - a[2][0]) / s, (a[1][0] - a[0][1]) / s};
  } else if (a[0][0] > a[1][1] && a[0][0] > a[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + a[0][0] - a[1][1] - a[2][2]);
    q = {(a[2][1] - a[1][2]) / s, 0.25 * s, (a[0][1] + a[1][0]) / s, (a[0][2] + a[2][0]) / s};
  } else if (a[1][1] > a[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + a[1][1] - a[0][0] - a[2][2]);
    q = {(a[0][2] - a[2][0]) / s, (a[0][1] + a[1][0]) / s, 0.25 * s, (a[1][2] + a[2][1]) / s};
  } else {
    const double s = 2.0 * std::sqrt(1.0 + a[2][2] - a[0][0] - a[1][1]);
    q = {(a[1][0] - a[0][1]) / s, (a[0][2] + a[2][0]) / s, (a[1][2] + a[2][1]) / s, 0.25 * s};
  }
  return normalized(q);
}

struct PrincipalAxes {
  Vec3 moments;  // eigenvalues
  Mat3 axes;     // columns: unit eigenvectors, a proper rotation (det = +1)
};

// Cyclic Jacobi rotations on a symmetric 3x3 matrix.
inline PrincipalAxes principal_axes(Mat3 m) {
  Mat3 v;
  v.a = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = m.a[0][1] * m.a[0][1] + m.a[0][2] * m.a[0][2] + m.a[1][2] * m.a[1][2];
    const double scale = m.a[0][0] * m.a[0][0] + m.a[1][1] * m.a[1][1] + m.a[2][2] * m.a[2][2];
    if (off <= 1e-30 * scale || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (m.a[p][q] == 0.0) continue;
        const double theta = (m.a[q][q] - m.a[p][p]) / (2.0 * m.a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {  // m <- m J
          const double mkp = m.a[k][p], mkq = m.a[k][q];
          m.a[k][p] = c * mkp - s * mkq;
          m.a[k][q] = s * mkp + c * mkq;
        }
        for (int k = 0; k < 3; ++k) {  // m <- J^T m
          const double mpk = m.a[p][k], mqk = m.a[q][k];
          m.a[p][k] = c * mpk - s * mqk;
          m.a[q][k] = s * mpk + c * mqk;
        }
        for (int k = 0; k < 3; ++k) {  // v <- v J
          const double vkp = v.a[k][p], vkq = v.a[k][q];
          v.a[k][p] = c * vkp - s * vkq;
          v.a[k][q] = s * vkp + c * vkq;
        }
      }
  }
  // Make the eigenvector frame right-handed.
  const Vec3 c0 = v.column(0), c1 = v.column(1), c2 = v.column(2);
  if (dot(cross(c0, c1), c2) < 0.0)
    for (int k = 0; k < 3; ++k) v.a[k][2] = -v.a[k][2];
  return {{m.a[0][0], m.a[1][1], m.a[2][2]}, v};
}

}  // namespace laden::dem
