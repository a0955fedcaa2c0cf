// File: merge_narrow_faces.h
// Virtual topology at face level (SizingRequest.small_feature_tolerance): a
// face narrower than the tolerance is merged with a neighbour and meshed as
// one face with it, so the mesh no longer follows the edge between them;
// the output still gives each element the id of the input face it lies on.
#pragma once

#include <vector>

#include "core/mesh/surface.h"
#include "core/topology/face_regions.h"
#include "core/topology/triangle_adjacency.h"

namespace bicameral {

// Width of a region, tested against a tolerance: the region is narrower
// than `tolerance` when every sample of it (its triangles' centroids, edge
// midpoints and nodes) lies within tolerance / 2 of its boundary (the
// largest inscribed circle has a diameter under the tolerance).
bool narrower_than(const Surface& surface, const TriangleAdjacency& adjacency, const std::vector<int>& triangles,
                   double tolerance);

// Merges every region narrower than `tolerance` with the neighbour it shares
// the longest boundary with (ties: the lower region index), unless the
// union could not be flattened (region_shape); then the next neighbour.
// Regions are taken in index order; a merged set keeps merging.
// @return #regions: the merged set of each region, as the smallest region
//         index in it
std::vector<int> merge_narrow_regions(const Surface& surface, const TriangleAdjacency& adjacency,
                                      const FaceRegions& regions, double tolerance);

}  // namespace bicameral
