// File: quad_metrics.h
// Shape measures of one quadrilateral in 3D: the per-element numbers behind
// the quad part of the quality report (DESIGN.md §7).
#pragma once

#include <array>

#include "core/geom/vec.h"

namespace bicameral {

struct QuadMetrics {
  // The vector area ½·(P2−P0)×(P3−P1) is below rounding resolution
  // (8·ε·d_max², d_max the longer diagonal), an edge is shorter than
  // 8·ε·l_max (two coincident nodes), or a coordinate is not finite. The shape
  // fields then hold their limits (SJ 0, angles 0/360, skew 90, warp 180) and
  // should not be averaged.
  bool degenerate = false;
  // The vector area points against the reference normal. Never set for a
  // degenerate quad or when the reference normal is zero or not finite.
  bool inverted = false;
  // |vector area| (length unit squared); the area of a planar convex quad.
  double area = 0.0;
  // Scaled Jacobian: min over the corners of |e1 × e2| / (|e1|·|e2|), e1, e2
  // the two edges leaving the corner, signed + when (e1 × e2) agrees with the
  // reference normal (e1 towards the next node, e2 towards the previous one).
  // The sine of the worst corner angle: 1 for a square, sin 60° for a 60°
  // rhombus, <= 0 at a reflex or folded corner. Range [−1, 1].
  double scaled_jacobian = 0.0;
  // Smallest and largest interior corner angle (degrees), measured from e1 to
  // e2 counter-clockwise about the reference normal: in (0, 180) at a convex
  // corner, above 180 at a reflex one (all four are reflex when inverted).
  double min_angle_deg = 0.0;
  double max_angle_deg = 0.0;
  // |90° − angle between the two mid-lines| (degrees), the mid-lines joining
  // the midpoints of opposite edges. 0 for a rectangle, 30 for a 60° rhombus.
  double skew_deg = 0.0;
  // Angle between the normals of the two triangles of a diagonal split
  // (degrees), the larger over the two diagonals. 0 when planar.
  double warp_deg = 0.0;
};

// Measures the quad p[0..3] (counter-clockwise seen from outside);
// `reference_normal` is the outward surface normal there (any length). When
// it is zero or not finite the quad's own normal stands in for the signs.
QuadMetrics quad_metrics(const std::array<Vec3, 4>& p, const Vec3& reference_normal);

// Scaled Jacobian of a planar quad (counter-clockwise): min over corners of
// cross(next - p, prev - p) / (|next - p| |prev - p|); <= 0 means inverted,
// -1 for a zero-length side. The quad route's inner loops measure with it.
double quad_scaled_jacobian2(const std::array<Vec2, 4>& q);

// Aspect of a planar quad: the ratio of its two mid-lines (joining the
// midpoints of opposite sides), >= 1; 1 for a square, a trapezoidal ring
// cell measured by its mean width. +inf when a mid-line vanishes.
double quad_aspect2(const std::array<Vec2, 4>& q);

}  // namespace bicameral
