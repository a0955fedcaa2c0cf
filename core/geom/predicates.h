// File: predicates.h
// Exact geometric predicates in the plane. Every orientation or in-circle
// decision of the core goes through here; no other file compares a
// determinant with an epsilon. A floating-point filter answers most calls;
// when its error bound cannot decide the sign, the determinant is evaluated
// exactly with floating-point expansions (Shewchuk, "Adaptive Precision
// Floating-Point Arithmetic and Fast Robust Geometric Predicates", 1997).
#pragma once

#include <cmath>

#include "core/geom/vec.h"

namespace bicameral {

enum class Orientation { kNegative = -1, kZero = 0, kPositive = 1 };

namespace predicates_detail {

// Half an ulp of 1 (2^-53) and the error bounds of the floating-point
// filters (Shewchuk, section 4). The filters are inline: the mesher asks
// them hundreds of millions of times, and the call cost more than the
// filter. They assume no fused multiply-add contraction of their products
// (the project compiles with -ffp-contract=off).
inline constexpr double kEpsilon = 1.1102230246251565e-16;
inline constexpr double kOrientErrBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;
inline constexpr double kInCircleErrBound = (10.0 + 96.0 * kEpsilon) * kEpsilon;

inline Orientation sign_of(double d) {
  return d > 0.0 ? Orientation::kPositive : (d < 0.0 ? Orientation::kNegative : Orientation::kZero);
}

// Exact evaluation where the filter cannot certify the sign (predicates.cpp).
Orientation orient2d_uncertain(const Vec2& a, const Vec2& b, const Vec2& c);
Orientation incircle_uncertain(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d);

}  // namespace predicates_detail

// kPositive if a, b, c turn counter-clockwise, kNegative if clockwise,
// kZero if they are exactly collinear.
inline Orientation orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  using namespace predicates_detail;
  const double detleft = (a.x() - c.x()) * (b.y() - c.y());
  const double detright = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detleft - detright;
  double detsum;
  // When the two products have opposite signs (or one is zero) no
  // cancellation can occur and the rounded difference has the right sign.
  if (detleft > 0.0) {
    if (detright <= 0.0) return sign_of(det);
    detsum = detleft + detright;
  } else if (detleft < 0.0) {
    if (detright >= 0.0) return sign_of(det);
    detsum = -detleft - detright;
  } else {
    return sign_of(det);
  }
  const double errbound = kOrientErrBound * detsum;
  if (det >= errbound || -det >= errbound) return sign_of(det);
  return orient2d_uncertain(a, b, c);
}

// kPositive if d lies strictly inside the circle through a, b, c (given
// counter-clockwise), kNegative if strictly outside, kZero if on it.
inline Orientation incircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  using namespace predicates_detail;
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double alift = adx * adx + ady * ady;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double blift = bdx * bdx + bdy * bdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double clift = cdx * cdx + cdy * cdy;
  const double det = alift * (bdxcdy - cdxbdy) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift +
                           (std::fabs(cdxady) + std::fabs(adxcdy)) * blift +
                           (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  const double errbound = kInCircleErrBound * permanent;
  if (det > errbound || -det > errbound) return sign_of(det);
  return incircle_uncertain(a, b, c, d);
}

// Twice the signed area of (a, b, c), inexact; for constructions only.
inline double signed_area2(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

}  // namespace bicameral
