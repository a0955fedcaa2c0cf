// File: triangle_metrics.h
// Shape measures of one triangle in 3D: the per-element numbers behind the
// triangle part of the quality report (DESIGN.md §7).
#pragma once

#include "core/geom/vec.h"

namespace bicameral {

struct TriangleMetrics {
  // |AB × AC| is below what the rounding of the cross product can resolve
  // (8·ε·l_max², ε = DBL_EPSILON: differences of doubles are exact to relative
  // ε/2, each cross component is a difference of two such products), or a
  // coordinate is not finite. The shape fields then hold their limits
  // (0°, 180°, gamma 0, aspect +inf) and should not be averaged.
  bool degenerate = false;
  // The element normal AB × AC points against the reference normal
  // (negative dot product). Never set for a degenerate triangle or when the
  // reference normal is zero or not finite.
  bool inverted = false;
  // Area (length unit squared).
  double area = 0.0;
  // Smallest and largest corner angle (degrees); 60 and 60 when equilateral.
  double min_angle_deg = 0.0;
  double max_angle_deg = 0.0;
  // Gmsh's gamma: 2·r_in / R_circ = 4 sinA sinB sinC / (sinA + sinB + sinC)
  // = 16·area² / ((a+b+c)·a·b·c). 1 when equilateral, 0 when degenerate.
  double gamma = 0.0;
  // Longest edge over shortest altitude, times √3/2 so that the equilateral
  // triangle gives 1: (√3/2)·l_max / (2·area/l_max) = √3·l_max² / (4·area).
  // Always >= 1 (unitless).
  double aspect_ratio = 0.0;
};

// Measures the triangle (a, b, c); `reference_normal` is the outward normal of
// the surface there (any length), used only for the orientation check.
TriangleMetrics triangle_metrics(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& reference_normal);

}  // namespace bicameral
