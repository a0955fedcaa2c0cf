// File: smooth_surface.cpp
#include "core/flatten/smooth_surface.h"

#include <cmath>

namespace bicameral {

std::vector<Vec3> corner_normals(const std::vector<Vec3>& p, const std::vector<std::array<int, 3>>& triangles) {
  std::vector<Vec3> normals(p.size(), Vec3::Zero());
  for (const auto& t : triangles) {
    const Vec3 n = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).normalized();
    if (!n.allFinite()) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = p[t[(k + 1) % 3]] - p[t[k]], b = p[t[(k + 2) % 3]] - p[t[k]];
      const double angle = std::atan2(a.cross(b).norm(), a.dot(b));
      if (std::isfinite(angle)) normals[t[k]] += angle * n;
    }
  }
  for (Vec3& n : normals) {
    const double len = n.norm();
    n = len > 0 ? Vec3(n / len) : Vec3::Zero();
  }
  return normals;
}

Vec3 smooth_point(const std::vector<Vec3>& points, const std::vector<Vec3>& normals, const std::array<int, 3>& t,
                  const Vec3& w) {
  const Vec3 p = w[0] * points[t[0]] + w[1] * points[t[1]] + w[2] * points[t[2]];
  Vec3 move = Vec3::Zero();
  for (int k = 0; k < 3; ++k) move -= w[k] * (p - points[t[k]]).dot(normals[t[k]]) * normals[t[k]];
  return p + 0.5 * move;
}

}  // namespace bicameral
