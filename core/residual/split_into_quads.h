// File: split_into_quads.h
// The all-quad step shared by every quad face (issue 5 item 3), on a
// triangle mesh made at twice the quad size: adjacent triangles are paired
// into quads where the pair makes a good one (greedy matching), each such
// quad is split into 4 and each triangle left over into 3 (through edge
// midpoints and centres), then the quads are smoothed. Every input gives
// quads only, whatever its parity (no perfect matching is needed); a
// triangle with angles >= a gives quads with angles >= a.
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

// Pairs of adjacent triangles to merge into one quad before the split: a
// greedy matching over interior edges, best quad (scaled Jacobian) first,
// only pairs whose quad reaches min_sj and whose triangles are in the same
// group (#triangles; -1 = never paired); then augmenting paths of up to 4
// pairs (each at SJ >= max(min_sj, 0.7)) pair two leftovers at a time.
// @return #triangles: the partner of each triangle, or -1.
std::vector<int> pair_triangles(const TriMesh2& tri, const std::vector<int>& group, double min_sj);

// @param[in] tri      counter-clockwise triangles
// @param[in] partner  empty, or pair_triangles(): a paired triangle and its
//                     partner become one quad, split into 4 through its side
//                     midpoints and centre (an unpaired one into 3)
// @param[in] given    midpoints to use instead of the exact ones; the i-th
//                     becomes point tri.points.size() + i of the result
// @param[in] pinned   empty, or #tri.points: nodes the smoother will not
//                     move; a paired quad with a corner above 130° at one
//                     is split into 7 instead, so that the node gets two
//                     quads (the side midpoints stay, so the split conforms)
// @return points: tri.points (unchanged, in order), the given midpoints, the
//   other edge midpoints (exact, the same from either side), one centre per
//   quad or unpaired triangle (four inner nodes per 7-split quad); parent =
//   the (first) triangle of each quad. InvalidArgument for a given midpoint
//   on no triangle edge, bad partners or pinned flags; the cancel token's
//   status.
absl::StatusOr<QuadMesh2> split_into_quads(const TriMesh2& tri, const std::vector<int>& partner,
                                           const std::vector<SegmentMidpoint>& given,
                                           const std::vector<bool>& pinned = {},
                                           const CancelToken* cancel = nullptr);

// Length-weighted smoothing of the free nodes (short edges pull less), then,
// for nodes whose worst incident quad stays below 0.9 in scaled Jacobian, a
// bounded pattern search that maximizes that worst value. A move is kept
// only if the worst incident quad improves, so no quad ever inverts.
// @param[in] fixed   #points: nodes that must not move
// @param[in] passes  sweeps over the nodes, 0 .. 100
absl::Status smooth_quads(QuadMesh2& mesh, const std::vector<bool>& fixed, int passes,
                          const CancelToken* cancel = nullptr);

// Places nodes the split made inside a chamber (cell centres and midpoints
// of edges between two chamber cells), which the smoother keeps fixed: a
// node with a quad below a scaled Jacobian of 0.9 goes where the most of its
// quads reach 0.9, then where the worst of them is best, never below
// min(0.5, its worst before); the others stay at the vertex average. The
// vertex average is right for a square or a trapezoid but not for a polar
// chamber's core kites (quad_chambers_test). A compass search per node.
// @param[in] movable  #points: the nodes that may move
// @param[in] passes   sweeps over them, 0 .. 100
absl::Status settle_chamber_split_nodes(QuadMesh2& mesh, const std::vector<bool>& movable, int passes,
                                        const CancelToken* cancel = nullptr);

// Scaled Jacobian of a planar quad: min over corners of
// cross(next - p, prev - p) / (|next - p| |prev - p|); <= 0 means inverted.
double quad_scaled_jacobian2(const std::array<Vec2, 4>& q);

}  // namespace bicameral
