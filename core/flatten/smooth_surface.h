// File: smooth_surface.h
// The smooth surface a triangle mesh samples, as mesh nodes are put on it:
// a point of an input triangle moved halfway to its Phong point (the mean
// of its projections onto the tangent planes at the triangle's corners,
// weighted by its barycentric coordinates; Boubekeur and Alexa 2008). Half
// the Phong move is exact to second order on a circle's chord and on a
// triangle inscribed in a sphere: at parameter t of a chord of half-angle
// theta the Phong move is 4 t (1 - t) r theta^2, the arc's height
// 2 t (1 - t) r theta^2. Continuous across triangles (an edge's points see
// its two corners only), and the corners themselves stay.
#pragma once

#include <array>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

// Unit normal at every point, the triangles' normals weighted by their
// angle there (zero at a point of degenerate triangles only: no move).
std::vector<Vec3> corner_normals(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles);

// The point of barycentric coordinates w in triangle t, on the smooth surface.
Vec3 smooth_point(const std::vector<Vec3>& points, const std::vector<Vec3>& normals, const std::array<int, 3>& t,
                  const Vec3& w);

}  // namespace bicameral
