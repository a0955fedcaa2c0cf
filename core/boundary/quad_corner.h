// File: quad_corner.h
// How a square-grid chamber (quads, or right triangles) fills a corner of
// interior angle α. Shared by the boundary stage, which spaces the corner's
// sides, and the chamber template, which lays the grid.
//
// An affine grid in a sector of angle β = α/m has cells that are rhombi of
// scaled Jacobian sin β. Where no m gives sin β >= 0.9 (α near 60° or
// 120°), the quadrant's square grid is mapped in polar coordinates instead:
// angle × c with c = β/90°, radius × b. Locally that scales a square by b
// radially and by b·c across, so its angles stay within 2·atan(c) and its
// sides within [b·c, b]; b = 1/√c centres the sides on s_l. The sides of
// the corner are then spaced b·s_l, which the boundary stage must know.
#pragma once

namespace bicameral {

struct QuadCornerPlan {
  int sectors = 1;           // m
  bool polar = false;        // the polar map instead of the affine grid
  double side_factor = 1.0;  // b: side node spacing in units of s_l
};

// The sector count of the affine grid: the squarest rhombi (largest sin β).
// @param alpha  the interior angle at the corner, radians, in (0, 2π)
int affine_grid_sectors(double alpha);

// The affine grid where it is square enough, else the polar map if one
// keeps the sides in band, else the affine grid anyway.
QuadCornerPlan plan_quad_corner(double alpha);

}  // namespace bicameral
