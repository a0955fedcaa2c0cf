// File: edge_polylines.cpp
#include "core/boundary/edge_polylines.h"

#include "absl/strings/str_format.h"

namespace bicameral {

absl::StatusOr<std::vector<Polyline3>> edge_polylines(const Surface& surface, const Topology& topology) {
  std::vector<Polyline3> lines;
  lines.reserve(topology.edges.size());
  for (std::size_t e = 0; e < topology.edges.size(); ++e) {
    std::vector<Vec3> pts;
    pts.reserve(topology.edges[e].nodes.size());
    for (int n : topology.edges[e].nodes) pts.push_back(surface.nodes[n]);
    auto line = Polyline3::create(std::move(pts));
    if (!line.ok())
      return absl::InternalError(absl::StrFormat("edge %d: %s", e, line.status().message()));
    lines.push_back(std::move(*line));
  }
  return lines;
}

}  // namespace bicameral
