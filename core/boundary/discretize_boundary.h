// File: discretize_boundary.h
// Edge discretization (DESIGN.md §3): every sub-edge of every CAD edge is
// given nodes by integrating 1/h along it, once for the whole surface.
#pragma once

#include "absl/status/statusor.h"
#include "core/boundary/boundary_discretization.h"
#include "core/mesh/cancel.h"
#include "core/mesh/surface.h"
#include "core/sizing/polyline.h"
#include "core/topology/topology.h"

namespace bicameral {

struct DiscretizeOptions {
  bool even_segments = false;  // all-quad faces: every sub-edge gets an even count
  std::int64_t max_nodes = 50'000'000;
};

// Arc lengths 0 < ... < length where an edge of this length is split into
// sub-edges (its virtual vertices inside the edge, sorted, once each), with
// 0 and length at the ends.
std::vector<double> sub_edge_cuts(double length, const EdgeSizeProfile& profile);

// @param[in] lines     the polyline of every topology edge (edge_polylines)
// @param[in] profiles  one EdgeSizeProfile per topology edge
// @return the discretization; InvalidArgument for a bad profile (size not
//         finite and > 0), ResourceExhausted past options.max_nodes.
absl::StatusOr<BoundaryDiscretization> discretize_boundary(const Surface& surface, const Topology& topology,
                                                           const std::vector<Polyline3>& lines,
                                                           const std::vector<EdgeSizeProfile>& profiles,
                                                           const DiscretizeOptions& options,
                                                           const CancelToken* cancel = nullptr);

// Fills every edge's curve_points: the nodes moved from their chords onto
// the curve the edge's polyline samples, so that a hole tessellated by 13
// chords and meshed by 16 segments is a 16-gon on the hole, not on the
// 13-gon; vertices and seams stay where they are.
void place_on_curves(const Topology& topology, const std::vector<Polyline3>& lines,
                     BoundaryDiscretization& boundary);

}  // namespace bicameral
