// File: hopf_lax.h
// The Hopf-Lax update shared by the size march and the look-up: the
// smallest size reachable at c from the edge ab when sizes are linear along
// the edge and grow by g per unit length from it.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/geom/vec.h"

namespace bicameral {

// min over t in [0, 1] of u_a + t (u_b - u_a) + g |c - (a + t (b - a))|; the
// function is convex in t and its stationary point has a closed form.
// INFINITY when the best point is an end (the caller's vertex updates,
// u + g |c - v|, cover that case) or the edge is degenerate.
inline double hopf_lax(const Vec2& a, double ua, const Vec2& b, double ub, const Vec2& c, double g) {
  const Vec2 e = b - a;
  const double len = e.norm();
  if (!(len > 0.0)) return INFINITY;
  const double k = -(ub - ua) / (g * len);
  if (!(std::fabs(k) < 1.0)) return INFINITY;
  const Vec2 ac = c - a;
  const double xc = ac.dot(e) / len;
  const double yc = std::fabs(e.x() * ac.y() - e.y() * ac.x()) / len;
  const double t = std::clamp((xc + k * yc / std::sqrt(1.0 - k * k)) / len, 0.0, 1.0);
  return ua + t * (ub - ua) + g * (c - (a + t * e)).norm();
}

}  // namespace bicameral
