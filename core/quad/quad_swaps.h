// File: quad_swaps.h
// Diagonal swaps of two quads sharing an edge: the topology changes the quad
// smoother (smooth_quads.h) cannot reach by moving nodes. The two quads
// (i, a, b, x) and (i, x, c, d) form a hexagon; either other diagonal pair
// of it may replace them, with the hexagon's free nodes re-optimized, kept
// only when the quads around the hexagon rank better, worst first.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/quad/quad_incidence.h"

namespace bicameral {

// Swaps the diagonal of the hexagon of quads q1 = (i, a, b, x) and
// q2 = (i, x, c, d), which share the edge i-x, if that ranks better.
// @return whether it swapped (then `inc` is updated)
bool try_swap(QuadMesh2& m, const std::vector<bool>& fixed, QuadIncidence& inc, int q1, int q2, int i);

// A node shared by too many quads has too small corners there, and no
// smoothing can open them: on a straight boundary k quads share 180°, at a
// 90° corner two quads get 45° each. A swap of two of its quads whose
// corners there are below min_angle (degrees) takes one quad away from it.
// Bounded: each node is visited once, with at most 6 swaps.
// Both swap passes poll `cancel` (may be null) before each try and return
// its status.
absl::Status swap_crowded_corners(QuadMesh2& m, const std::vector<bool>& fixed, QuadIncidence& inc, double min_angle,
                                  const CancelToken* cancel = nullptr);

// Any quad still below `threshold` in scaled Jacobian: a swap across each of
// its edges shared with another quad is tried. Chamber quads (all nodes
// fixed) keep theirs; a free node keeps at least 3 quads. Bounded: one sweep
// over the quads, and as many tries as there are quads.
absl::Status swap_bad_edges(QuadMesh2& m, const std::vector<bool>& fixed, QuadIncidence& inc, double threshold,
                            const CancelToken* cancel = nullptr);

}  // namespace bicameral
