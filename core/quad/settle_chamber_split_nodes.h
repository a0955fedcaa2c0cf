// File: settle_chamber_split_nodes.h
// The split's own nodes inside graded quad chambers (polar rings), placed
// before they are fixed with the rest of the chamber.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/quad/quad_mesh2.h"

namespace bicameral {

// Places nodes the split made inside a chamber (cell centres and midpoints
// of edges between two chamber cells), which the smoother keeps fixed: a
// node with a quad that is not near-ideal goes where the most of its
// quads are near-ideal (scaled Jacobian >= 0.9, aspect <= 1.5), then
// where the worst of them is best, its scaled Jacobian never below
// min(0.5, its worst before); the others stay at the vertex average. The
// vertex average is right for a square or a trapezoid but not for a polar
// chamber's core kites (quad_chambers_test). A compass search per node.
// @param[in] movable  #points: the nodes that may move
// @param[in] passes   sweeps over them, 0 .. 100
absl::Status settle_chamber_split_nodes(QuadMesh2& mesh, const std::vector<bool>& movable, int passes,
                                        const CancelToken* cancel = nullptr);

}  // namespace bicameral
