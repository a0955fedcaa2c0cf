// File: face_piece_geometry.h
// Internal to face_pieces.cpp: the plane geometry of cutting a face into
// pieces — the density grid that balances the cuts, a line's crossings with
// a loop, the chord tests, and the walk that turns an outer loop and its
// chords into the pieces' loops.
#pragma once

#include <vector>

#include "core/geom/vec.h"
#include "core/mesh/size_field.h"

namespace bicameral {

// Estimated triangles per cell of a grid over the face (0 outside it).
struct DensityGrid {
  Vec2 lo = Vec2::Zero();
  double cell = 1;
  int nx = 0, ny = 0;
  std::vector<double> weight;  // [j * nx + i]
};

// @param[in] loops  the face's loops (outer counter-clockwise, holes clockwise)
// @param[in] size   triangle size field; a cell holds area / (sqrt(3)/4 h^2)
//                   at its centre, if its centre is in the face
DensityGrid density_grid(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& loops,
                         const SizeField2& size, int cells);

// What a part holds along the axis it would be cut across.
struct Profile {
  double total = 0;     // estimated triangles
  int axis = 0;         // 0: cut by a line x = c (the part is wider than tall), 1: y = c
  double lo = 0, hi = 0;  // the part's extent along that axis
  double balanced = 0;  // c with `fraction` of the estimate below it
};

// @param[in] loops     a part's loops (outer first)
// @param[in] fraction  the share of the estimate the cut leaves below it
// @param[in] axis      0 or 1; -1: across the part's longer side
Profile part_profile(const DensityGrid& grid, const std::vector<Vec2>& points,
                     const std::vector<std::vector<int>>& loops, double fraction = 0.5, int axis = -1);

// Where the line {p : p[axis] = c} crosses the loop's segments, by the
// other coordinate; segment i runs from loop[i] to loop[i + 1].
struct Crossing {
  double coord;
  int segment;
};
std::vector<Crossing> line_crossings(const std::vector<Vec2>& points, const std::vector<int>& loop, int axis,
                                     double c);

// A chord between outer-loop positions a_pos and b_pos (nodes a, b); its
// interior nodes run from a to b.
struct Chord {
  int a_pos = -1, b_pos = -1;
  int a = -1, b = -1;
  std::vector<int> interior;
};

// Whether a segment from the outer loop's node at `pos` towards `to` leaves
// into the interior at 45° or more from both loop segments at the node.
bool meets_boundary_well(const std::vector<Vec2>& points, const std::vector<int>& outer, int pos, const Vec2& to);

// Closed segments [a, b] and [p, q] share a point (exact).
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q);

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);

// q inside the loop, by its winding number (exact side tests).
bool inside_loop(const std::vector<Vec2>& points, const std::vector<int>& loop, const Vec2& q);

// The outer loops of the parts the chords cut a loop into (each counter-
// clockwise, in order of their first loop segment).
std::vector<std::vector<int>> walk_cut_loops(const std::vector<int>& outer, const std::vector<Chord>& chords);

}  // namespace bicameral
