// File: split_into_quads.h
// The all-quad step shared by every quad face (issue 5 item 3): each
// triangle of a mesh made at twice the quad size is split into 3 quads
// through its edge midpoints and its centroid, then the quads are smoothed.
// Every input gives quads only, whatever its parity; a triangle with angles
// >= a gives quads with angles >= a, an equilateral one gives 60/90/120/90
// kites (scaled Jacobian sin 60° = 0.866).
//
// Conformity across faces: a boundary segment's midpoint is not invented
// here but given by the caller (the shared discretization's node between
// two coarse nodes), so neighbouring faces split it identically.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/front/tri_mesh2.h"
#include "core/geom/vec.h"
#include "core/mesh/cancel.h"

namespace bicameral {

struct QuadMesh2 {
  std::vector<Vec2> points;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise
  std::vector<int> parent;                // #quads: the triangle it was split from
};

// A given midpoint of the triangle edge {a, b} (a boundary segment).
struct SegmentMidpoint {
  int a = -1, b = -1;
  Vec2 point = Vec2::Zero();
};

// @param[in] tri    counter-clockwise triangles
// @param[in] given  midpoints to use instead of the exact ones; the i-th
//                   becomes point tri.points.size() + i of the result
// @return points: tri.points (unchanged, in order), the given midpoints, the
//   other edge midpoints (exact, the same from either side), one centroid per
//   triangle; quads k*3 .. k*3+2 come from triangle k. InvalidArgument for a
//   given midpoint on no triangle edge; the cancel token's status.
absl::StatusOr<QuadMesh2> split_into_quads(const TriMesh2& tri, const std::vector<SegmentMidpoint>& given,
                                           const CancelToken* cancel = nullptr);

// Length-weighted smoothing of the free nodes (short edges pull less), then,
// for nodes whose worst incident quad stays below 0.9 in scaled Jacobian, a
// bounded pattern search that maximizes that worst value. A move is kept
// only if the worst incident quad improves, so no quad ever inverts.
// @param[in] fixed   #points: nodes that must not move
// @param[in] passes  sweeps over the nodes, 0 .. 100
absl::Status smooth_quads(QuadMesh2& mesh, const std::vector<bool>& fixed, int passes,
                          const CancelToken* cancel = nullptr);

// Scaled Jacobian of a planar quad: min over corners of
// cross(next - p, prev - p) / (|next - p| |prev - p|); <= 0 means inverted.
double quad_scaled_jacobian2(const std::array<Vec2, 4>& q);

}  // namespace bicameral
