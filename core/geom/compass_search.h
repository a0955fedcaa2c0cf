// File: compass_search.h
// A compass (pattern) search for a node's place, shared by the chamber
// relaxation, the residual's polish and the quad route, each with its own
// rule for what is better: from the node, eight directions at a list of
// step sizes of a scale (the star's mean edge), and at each step up to
// `walks` moves, each to the best of the eight candidates. Bounded: at most
// steps · walks · 8 candidates.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "core/geom/vec.h"

namespace bicameral {

// The step sizes of the chamber relaxation and the residual's polish, in
// units of the scale.
inline constexpr double kCompassSteps[] = {0.3, 0.2, 0.1, 0.05, 0.025};

// @param[in,out] place     start; on return, the place found
// @param[in]     scale     step unit (> 0)
// @param[in]     steps     the step sizes, in units of scale, largest first
// @param[in]     walks     moves per step size
// @param[in]     improves  bool(const Vec2& p): true if p beats the best
//                          candidate so far, which it then records as the
//                          best (so the last true of a walk is its move)
// @return true if the place moved
// The eight unit directions, at multiples of 45°.
inline const std::array<Vec2, 8>& compass_directions() {
  static const std::array<Vec2, 8> directions = [] {
    std::array<Vec2, 8> d;
    for (int k = 0; k < 8; ++k) d[k] = Vec2(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4));
    return d;
  }();
  return directions;
}

template <std::size_t N, class Improves>
bool compass_search(Vec2& place, double scale, const double (&steps)[N], int walks, Improves&& improves) {
  const std::array<Vec2, 8>& directions = compass_directions();
  bool moved = false;
  for (double step : steps) {
    for (int walk = 0; walk < walks; ++walk) {
      const Vec2 here = place;
      bool improved = false;
      for (int d = 0; d < 8; ++d) {
        const Vec2 p = here + step * scale * directions[d];
        if (improves(p)) place = p, improved = true;
      }
      moved |= improved;
      if (!improved) break;
    }
  }
  return moved;
}

// With the steps kCompassSteps.
template <class Improves>
bool compass_search(Vec2& place, double scale, int walks, Improves&& improves) {
  return compass_search(place, scale, kCompassSteps, walks, improves);
}

}  // namespace bicameral
