// File: resolve_sources.h
// Puts each local control onto the topology: the nearest CAD vertex, the
// nearest point of the nearest CAD edge, or the nearest point of the nearest
// face, within a tolerance of one local size. An explicit topology reference
// wins over the location.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/boundary/virtual_geometry.h"
#include "core/sizing/polyline.h"
#include "core/topology/topology.h"

namespace bicameral {

// @param[in] edge_lines  the polyline of every topology edge
// @return one SourcePoint per control; InvalidArgument naming
//         "sizing.local_controls[i].location" (too far from the surface, an
//         edge point that sits on a vertex, or a face point closer than half
//         its local size to its face's boundary) or ".topology_ref" (no such
//         vertex node or face).
absl::StatusOr<std::vector<SourcePoint>> resolve_sources(const Surface& surface, const Topology& topology,
                                                         const std::vector<Polyline3>& edge_lines,
                                                         const std::vector<LocalControl>& controls);

}  // namespace bicameral
