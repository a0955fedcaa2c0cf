// File: given_boundary.h
// A face job of a fan-out brings the boundary discretization made for the
// whole surface elsewhere (another replica, or the client's own core). It is
// untrusted input: before the faces are meshed on it, it must be a
// discretization this surface could have, node for node, or the faces would
// not conform with the ones meshed elsewhere, or not mesh at all.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/boundary/boundary_discretization.h"
#include "core/mesh/surface.h"
#include "core/sizing/polyline.h"
#include "core/topology/topology.h"

namespace bicameral {

// Checks, with field paths under `path` (e.g. "face_job"): one entry per
// topology edge; per edge matching array lengths, at least two nodes, the
// end nodes on the edge's CAD vertices with their ids, arc lengths from 0
// to the edge's length strictly increasing, every node at its arc length on
// the edge (within 1e-9 of the surface's bounding-box diagonal), finite
// positive target sizes, one node on each virtual vertex of the edge's
// profile (`cuts`: sub_edge_cuts of each edge), an even segment count on
// each sub-edge when `even_segments`; over all edges, the interior node ids
// a permutation of [vertex count, node_count).
// @return OK, or InvalidArgument naming the first bad field.
absl::Status check_given_boundary(const BoundaryDiscretization& given, const Surface& surface,
                                  const Topology& topology, const std::vector<Polyline3>& lines,
                                  const std::vector<std::vector<double>>& cuts, bool even_segments,
                                  const std::string& path);

}  // namespace bicameral
