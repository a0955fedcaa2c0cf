// File: min_angle.h
// The smallest angle of a planar triangle, the quality the chamber patterns
// and the flips are judged by. A construction, not a predicate.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/geom/vec.h"

namespace bicameral {

// @return degrees; 0 for a triangle with a zero-length side.
inline double min_angle_deg(const Vec2& a, const Vec2& b, const Vec2& c) {
  double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
  if (la <= 0 || lb <= 0 || lc <= 0) return 0;
  // The smallest angle faces the shortest side: one arccosine, not three.
  if (lb < la) std::swap(la, lb);
  if (lc < la) std::swap(la, lc);
  return std::acos(std::clamp((lb + lc - la) / (2 * std::sqrt(lb * lc)), -1.0, 1.0)) * 180.0 / M_PI;
}

}  // namespace bicameral
