// File: edge_polylines.h
// The arc-length polyline of every CAD edge, built once per request and
// shared by the virtual geometry and the discretization.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/sizing/polyline.h"
#include "core/topology/topology.h"

namespace bicameral {

absl::StatusOr<std::vector<Polyline3>> edge_polylines(const Surface& surface, const Topology& topology);

}  // namespace bicameral
