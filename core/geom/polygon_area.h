// File: polygon_area.h
// Signed area of a closed loop of points (shoelace formula): positive when
// the loop runs counter-clockwise. Inexact; for classifying loops only.
#pragma once

#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

// @param[in] points  positions
// @param[in] loop    indices into points; the last closes to the first
inline double loop_signed_area(const std::vector<Vec2>& points, const std::vector<int>& loop) {
  double twice = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = points[loop[i]];
    const Vec2& q = points[loop[(i + 1) % loop.size()]];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * twice;
}

}  // namespace bicameral
