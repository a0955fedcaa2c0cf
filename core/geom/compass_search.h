// File: compass_search.h
// A compass (pattern) search for a node's place, shared by the chamber
// relaxation and the residual's polish, each with its own rule for what
// is better: from the node, eight directions at steps of 0.3, 0.2, 0.1,
// 0.05 and 0.025 of a scale (the star's mean edge), and at each step up
// to `walks` moves, each to the best of the eight candidates. Bounded:
// at most 5 · walks · 8 candidates.
#pragma once

#include <cmath>

#include "core/geom/vec.h"

namespace bicameral {

// @param[in,out] place     start; on return, the place found
// @param[in]     scale     step unit (> 0)
// @param[in]     walks     moves per step size
// @param[in]     improves  bool(const Vec2& p): true if p beats the best
//                          candidate so far, which it then records as the
//                          best (so the last true of a walk is its move)
// @return true if the place moved
template <class Improves>
bool compass_search(Vec2& place, double scale, int walks, Improves&& improves) {
  static constexpr double kSteps[] = {0.3, 0.2, 0.1, 0.05, 0.025};
  bool moved = false;
  for (double step : kSteps) {
    for (int walk = 0; walk < walks; ++walk) {
      const Vec2 here = place;
      bool improved = false;
      for (int d = 0; d < 8; ++d) {
        const double a = d * M_PI / 4;
        const Vec2 p = here + step * scale * Vec2(std::cos(a), std::sin(a));
        if (improves(p)) place = p, improved = true;
      }
      moved |= improved;
      if (!improved) break;
    }
  }
  return moved;
}

}  // namespace bicameral
