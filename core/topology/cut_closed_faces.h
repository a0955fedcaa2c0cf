// File: cut_closed_faces.h
// A face that cannot be flattened (no boundary loop: a sphere, an ellipsoid;
// or a handle: a torus) is cut into pieces that can: by a plane through its
// area centroid across one of its principal axes (the one whose pieces are
// flattest, below), splitting its triangles exactly along the plane, so
// that the cut is a smooth curve and not a zigzag of input edges.
// build_cut_topology repeats this on every piece that still does not
// flatten. The pieces keep the face's id.
#pragma once

#include <utility>
#include <vector>

#include "core/mesh/surface.h"
#include "core/topology/topology.h"

namespace bicameral {

// One region cut by one plane.
struct PlaneCut {
  // #T after the cut: +1 or -1, the side of the plane each triangle of the
  // region lies on; 0 for triangles of other regions.
  std::vector<int> side;
  // Triangles of the region on each side.
  int positive = 0, negative = 0;
};

// Cuts one region by a plane across a principal axis, through its area
// centroid or moved from it by up to 30% of the region's extent (so the plane
// always has some of the region's area on each side): the axis whose plane
// has the largest signed area of the region projected on it from both sides
// (twice the cross-section of a closed surface's solid; the longest axis on
// a tie), or one scoring 80% of that, placed to keep clear of `clearance`
// (the controls' sources: a chamber then lies in one piece), else as far
// from them as it gets. Nodes within 15% of an edge's length from the plane count as on it
// (the cut passes through them), so no sliver is made. A split triangle's
// first part keeps its index and the others are appended, with the parent's
// face id and orientation; new nodes are appended. A triangle of another
// region on a crossed edge is split at the crossing too, so the surface
// stays conforming.
// @param[in] region     the region's triangle indices
// @param[in,out] seams  node pairs of earlier cuts: a pair this plane
//                       crosses is replaced by its two halves
PlaneCut cut_region(Surface& surface, const std::vector<int>& region, std::vector<std::pair<int, int>>& seams,
                    const std::vector<CutClearance>& clearance = {});

}  // namespace bicameral
