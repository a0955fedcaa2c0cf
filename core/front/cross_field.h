// File: cross_field.h
// The cross field a right-angled front follows (issue 5, item 3: a
// right-angled frontal triangulation, recombined into quads). A cross is a
// pair of perpendicular directions, an angle modulo 90°. Here it is the
// direction of the domain's nearest loop segment, so that rows of quads run
// along the boundary, the holes and the chamber loops; where two loops are
// equally near (the medial axis) the cross jumps and the fronts meet there
// with a seam. Gmsh's Frontal-Delaunay for quads (Remacle et al., "A
// frontal Delaunay quad mesh generator using the L-infinity norm", 2013)
// takes its cross from the closest boundary in the same way.
#pragma once

#include <vector>

#include "core/front/planar_domain.h"
#include "core/geom/vec.h"

namespace bicameral {

class CrossField2 {
 public:
  // The loops' segments bucketed in a uniform grid of about one segment per
  // cell. An empty domain gives the axis-aligned cross everywhere.
  explicit CrossField2(const PlanarDomain& domain);

  // The cross at p as its first axis, a unit vector at an angle in
  // [0°, 90°): the second axis is its left perpendicular.
  Vec2 axis_at(const Vec2& p) const;

 private:
  struct Segment {
    Vec2 a, b;
    Vec2 axis;  // the segment's direction folded into [0°, 90°)
  };
  int cell_of(double x, double lo, int n) const;

  std::vector<Segment> segments_;
  Vec2 lo_ = Vec2::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_, cell_segments_;  // CSR: segments touching each cell
};

}  // namespace bicameral
