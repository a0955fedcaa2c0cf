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

// What a user who clicked a little off would have meant, so that nothing is
// refused that a more precise click would have placed: a face point closer
// than half its local size to its face's boundary becomes an edge point at
// its projection there (a vertex control where that projection is within
// half a local size of a CAD vertex); an edge point closer than half its
// local size to a CAD vertex (on it, or a little off) becomes that vertex;
// a vertex control with no CAD vertex within its local size but an edge
// there becomes an edge point, else a face point. Controls with a
// topology_ref are left as given. Each change is reported as a warning
// naming the control. What none of these fit is left for resolve_sources to
// refuse.
// @param[in,out] controls  kind and location are updated in place
// @return one warning per control changed
std::vector<RequestWarning> snap_controls(const Surface& surface, const Topology& topology,
                                          const std::vector<Polyline3>& edge_lines,
                                          std::vector<LocalControl>& controls);

}  // namespace bicameral
