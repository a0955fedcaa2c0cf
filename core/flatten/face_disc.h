// File: face_disc.h
// A curved face's tessellation as a topological disc, ready to be flattened
// (DESIGN.md §5). The face's own triangles come first, renumbered over the
// face's nodes; every boundary loop but the outer one (holes, or the second
// rim of a cylinder) is filled virtually with a fan to one added centre
// node, so that both flattening solvers (free conformal and fixed convex
// boundary) see a disc. Virtual nodes and triangles follow the real ones and
// never reach the chart's point location: they only steer the solve.
//
// Why virtual filling, not fixed inner loops or a free boundary on holes:
// Floater's bijectivity theorem (convex outer boundary, each interior node a
// convex combination of its neighbours) holds for discs only; a hole fixed
// on a convex polygon can fold, and a free-boundary conformal map of an
// annulus is not unique up to similarity (z + c/z is conformal too), so the
// least-squares solve can pick a folded blend. The fan makes the hole a
// star-shaped polygon in the fixed solve and removes that freedom in the
// free one.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geom/vec.h"
#include "core/mesh/surface.h"
#include "core/topology/topology.h"

namespace bicameral {

struct FaceDisc {
  int face_id = 0;
  // #V positions: real nodes [0, real_nodes), then one virtual centre per hole.
  std::vector<Vec3> points;
  // #real_nodes index into Surface::nodes of each real node.
  std::vector<int> surface_nodes;
  // #F triangles over points, counter-clockwise seen from the face's outside:
  // real ones [0, real_triangles) in the order of TopoFace::triangles, then
  // the virtual fans.
  std::vector<std::array<int, 3>> triangles;
  std::size_t real_nodes = 0;
  std::size_t real_triangles = 0;
  // The loop left open (the longest in 3D): its nodes in order with the
  // face on the left, i.e. counter-clockwise once flattened.
  std::vector<int> outer_loop;
  // The filled loops, each with the face on the left (clockwise once flattened).
  std::vector<std::vector<int>> holes;
};

// Builds the disc of one face from its triangles.
// @param[in] surface  the validated surface
// @param[in] face     the face; its triangles must form one connected,
//                     consistently oriented, edge-manifold patch
// @return the disc; FailedPrecondition naming the face when it cannot be
//         flattened without a cut: no boundary loop (closed, sphere-like),
//         a handle (genus > 0), several components, a node where the
//         boundary pinches, or an edge used by 3+ triangles or twice in one
//         direction.
absl::StatusOr<FaceDisc> make_face_disc(const Surface& surface, const TopoFace& face);

}  // namespace bicameral
