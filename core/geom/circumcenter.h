// File: circumcenter.h
// Circumcentre of a triangle, an inexact construction (the predicates that
// decide anything stay exact in predicates.h).
#pragma once

#include <cmath>

#include "core/geom/vec.h"

namespace bicameral {

// Computed relative to a for accuracy; false if the triangle is
// (numerically) flat or the result is not finite.
inline bool circumcenter(const Vec2& a, const Vec2& b, const Vec2& c, Vec2* center) {
  const double bx = b.x() - a.x(), by = b.y() - a.y();
  const double cx = c.x() - a.x(), cy = c.y() - a.y();
  const double d = 2.0 * (bx * cy - by * cx);
  if (!(std::fabs(d) > 0.0)) return false;
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  *center = Vec2(a.x() + (cy * b2 - by * c2) / d, a.y() + (bx * c2 - cx * b2) / d);
  return std::isfinite(center->x()) && std::isfinite(center->y());
}

}  // namespace bicameral
