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
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  if (la <= 0 || lb <= 0 || lc <= 0) return 0;
  auto angle = [](double opp, double s1, double s2) {
    return std::acos(std::clamp((s1 * s1 + s2 * s2 - opp * opp) / (2 * s1 * s2), -1.0, 1.0));
  };
  return std::min({angle(la, lb, lc), angle(lb, lc, la), angle(lc, la, lb)}) * 180.0 / M_PI;
}

}  // namespace bicameral
