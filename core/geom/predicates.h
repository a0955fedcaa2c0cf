// File: predicates.h
// Exact geometric predicates in the plane. Every orientation or in-circle
// decision of the core goes through here; no other file compares a
// determinant with an epsilon. A floating-point filter answers most calls;
// when its error bound cannot decide the sign, the determinant is evaluated
// exactly with floating-point expansions (Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997).
#pragma once

#include "core/geom/vec.h"

namespace bicameral {

enum class Orientation { kNegative = -1, kZero = 0, kPositive = 1 };

// kPositive if a, b, c turn counter-clockwise, kNegative if clockwise,
// kZero if they are exactly collinear.
Orientation orient2d(const Vec2& a, const Vec2& b, const Vec2& c);

// kPositive if d lies strictly inside the circle through a, b, c (given
// counter-clockwise), kNegative if strictly outside, kZero if on it.
Orientation incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

// Twice the signed area of (a, b, c), inexact; for constructions only.
inline double signed_area2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace bicameral
