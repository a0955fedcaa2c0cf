// File: face_regions.h
// The faces of a tessellation as regions of triangles: connected across
// manifold edges that carry the same face id (any edge, without ids) and are
// neither creases nor seams. A crease is an edge whose dihedral angle exceeds
// the feature angle, except the folds of a coarsely tessellated fillet:
// there the bend is spread over a band of parallel folds that turn the same
// way, while a crease has (near-)flat surface on both sides of it.
#pragma once

#include <cstddef>
#include <vector>

#include "core/mesh/surface.h"
#include "core/topology/triangle_adjacency.h"

namespace bicameral {

// Per edge of `adjacency`: true where the edge is a crease. An edge is
// sharp when the normals of its two triangles are more than
// feature_angle_deg apart. A sharp edge of at most 50 degrees is a fillet
// fold, not a crease, when folds of the same sense, roughly parallel, of at
// least a third of its bend and at most 50 degrees sit across both of its
// triangles (the middle of a band), or across one of them a fold at least as
// sharp that is itself in the middle of a band (the first fold of a band
// that sharpens inwards). Sharper folds are creases (a box's edges, even
// with one triangle pair per side). Only manifold, consistently oriented
// edges can be creases.
std::vector<bool> crease_edges(const Surface& surface, const TriangleAdjacency& adjacency, double feature_angle_deg);

struct FaceRegions {
  // #T region of each triangle.
  std::vector<int> region_of_triangle;
  // CAD face id of each region: the triangles' id, or 1.. in order of the
  // regions' first triangles when the surface has no ids.
  std::vector<int> region_id;
  std::size_t count() const { return region_id.size(); }
};

// Regions in order of their first triangle.
// @param[in] crease  per adjacency edge (crease_edges())
// @param[in] seam    per adjacency edge, or empty: cuts no region crosses
FaceRegions face_regions(const Surface& surface, const TriangleAdjacency& adjacency, const std::vector<bool>& crease,
                         const std::vector<bool>& seam);

// Whether a set of triangles can be flattened as one face: one connected,
// edge-manifold patch with at least one boundary loop, no pinched boundary
// node and no handle (Euler characteristic 2 - loops): a disc with holes.
struct RegionShape {
  bool manifold = true;   // no edge used by 3+ of its triangles, none pinched
  int boundary_loops = 0;
  long long euler = 0;    // V - E + F
  bool flattens() const { return manifold && boundary_loops > 0 && euler == 2 - boundary_loops; }
  // Closed or with a handle, but otherwise well formed: a cut can help.
  bool needs_cut() const { return manifold && !flattens(); }
};

// @param[in] triangles  a connected set of triangle indices
RegionShape region_shape(const Surface& surface, const TriangleAdjacency& adjacency, const std::vector<int>& triangles);

// Triangle indices of each region, increasing.
std::vector<std::vector<int>> region_triangles(const std::vector<int>& region_of_triangle, std::size_t regions);

}  // namespace bicameral
