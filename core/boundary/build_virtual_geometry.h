// File: build_virtual_geometry.h
// Builds the virtual geometry of a request (see virtual_geometry.h): the
// sources, their soft points and virtual vertices, and the size profile of
// every edge, ready for discretize_boundary.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/boundary/virtual_geometry.h"
#include "core/sizing/polyline.h"
#include "core/topology/topology.h"

namespace bicameral {

// @param[in] lines  the polyline of every topology edge (same order)
// @return InvalidArgument naming the control for a source off the surface
//         or a bad law parameter.
absl::StatusOr<VirtualGeometry> build_virtual_geometry(const Surface& surface, const Topology& topology,
                                                       const std::vector<Polyline3>& lines,
                                                       const SizingRequest& sizing);

}  // namespace bicameral
