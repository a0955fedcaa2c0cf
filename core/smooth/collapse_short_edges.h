// File: collapse_short_edges.h
// Collapses of edges much shorter than the size field asks (DESIGN.md §7's
// conformity band is [1/√2, √2]). Where fronts close, or meet a chamber
// loop or a corner, the frontal mesher leaves a few edges near half the
// target length; neither smoothing (it keeps the node count) nor flips
// remove them. Collapsing such an edge removes one node; its neighbours are
// smoothed afterwards (mesh_planar_domain.cpp).
//
// Edge a-b (at least one free node) is a candidate when
// |ab| < kCollapseBelow · (h(a) + h(b)) / 2; shortest first. A free node
// collapses onto a fixed one; two free nodes meet at the best of a few
// places (midpoint, either end, the mean of their neighbours). The two
// nodes must share exactly the two nodes opposite the edge (the mesh stays
// manifold). A place passes if every changed triangle stays
// counter-clockwise (exact orient2d), no new edge is longer than
// kCollapseLongest times its target, and their smallest angle stays at
// least min(the stars' smallest angle before, floor_deg). Where the best
// place fails the angle test, or (two free nodes) no place passes at all,
// four Laplacian sweeps over the kept node and the free nodes of its ring
// follow, from the best place or from the ring's mean, and the collapse is
// made if every triangle they touch is then counter-clockwise and passes
// the angle test (those moves are kept with it). Each node is removed at
// most once, so the pass ends after at most #free nodes collapses.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/size_field.h"
#include "core/mesh/tri_mesh2.h"
#include "core/mesh/cancel.h"

namespace bicameral {

inline constexpr double kCollapseBelow = 0.75;   // inside 1/√2
inline constexpr double kCollapseLongest = 1.3;  // just inside √2

struct CollapseResult {
  int collapsed = 0;
  // #points of the compacted mesh: true for nodes whose star changed.
  std::vector<bool> touched;
};

// @param[in,out] mesh       triangles counter-clockwise; compacted on return
//                           (removed nodes and triangles dropped; fixed nodes
//                           keep their indices, since they come first)
// @param[in,out] fixed      #points: true = never moves nor disappears;
//                           compacted with the mesh
// @param[in]     size       target edge length field
// @param[in]     floor_deg  the smallest angle a collapse may leave (if it was larger)
// @param[in,out] sizes      optional, #points: the size field at each node's
//                           place where the caller knows it (> 0; 0 = ask);
//                           on return, compacted with the mesh, the same for
//                           every node a collapse did not move (0 for those it did)
// @param[in]     cancel     polled (may be null)
// @return the collapses; InvalidArgument if fixed or sizes has the wrong
//   length or the size field returns a non-finite or non-positive value; the
//   token's status, the mesh then part-collapsed: discard it.
absl::StatusOr<CollapseResult> collapse_short_edges(TriMesh2& mesh, std::vector<bool>& fixed,
                                                    const SizeField2& size, double floor_deg,
                                                    std::vector<double>* sizes = nullptr,
                                                    const CancelToken* cancel = nullptr);

}  // namespace bicameral
