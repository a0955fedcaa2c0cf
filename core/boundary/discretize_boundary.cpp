// File: discretize_boundary.cpp
#include "core/boundary/discretize_boundary.h"

#include <algorithm>

#include "absl/strings/str_format.h"
#include "core/mesh/status_macros.h"
#include "core/sizing/place_nodes.h"
#include "core/sizing/polyline.h"

namespace bicameral {
namespace {

// Fewest segments an edge needs so that each loop through it has >= 3
// nodes, whatever the sizes (a hole smaller than the elements is still a
// hole); an all-quad face meshes the loops of every other node, so its
// loops need >= 6.
std::vector<int> min_segments_per_edge(const Topology& topology, bool even) {
  // A quad face meshes every other node first: its loops need 8 nodes for
  // a coarse quadrilateral. With 6, a coarse triangle of a rim spaced
  // unevenly (a coarsening control at its vertex) missed the tube's other
  // rim, which then lay outside it (random_cad_requests seed 11 #0).
  const int least = even ? 8 : 3;
  std::vector<int> min_segments(topology.edges.size(), 1);
  for (const auto& face : topology.faces)
    for (const auto& loop : face.loops) {
      const int k = static_cast<int>(loop.uses.size());
      const int need = (least + k - 1) / k;
      for (const auto& use : loop.uses) min_segments[use.edge] = std::max(min_segments[use.edge], need);
    }
  return min_segments;
}

// Arc lengths [0 .. L] of the nodes of one edge: each sub-edge between
// virtual vertices is placed separately. `virtual_nodes` gets the index of
// the node on each virtual vertex.
absl::StatusOr<std::vector<double>> place_edge_nodes(double length, const EdgeSizeProfile& profile,
                                                     int min_segments, bool even, int max_segments,
                                                     std::vector<std::size_t>& virtual_nodes,
                                                     const CancelToken* cancel) {
  const std::vector<double> cuts = sub_edge_cuts(length, profile);
  const int pieces = static_cast<int>(cuts.size()) - 1;
  std::vector<double> arc = {0.0};
  for (int p = 0; p < pieces; ++p) {
    const double a = cuts[p], b = cuts[p + 1];
    NodePlacementOptions opt;
    opt.even = even;
    // Spread the edge's minimum over its pieces.
    opt.min_segments = std::max(1, (min_segments + pieces - 1) / pieces);
    opt.max_segments = max_segments;
    opt.cancel = cancel;
    for (double k : profile.kinks)
      if (k > a && k < b) opt.breakpoints.push_back(k - a);
    BICAMERAL_ASSIGN_OR_RETURN(std::vector<double> local,
                               place_nodes(b - a, [&](double s) { return profile.size(a + s); }, opt));
    for (std::size_t i = 1; i < local.size(); ++i) arc.push_back(a + local[i]);
    if (p + 1 < pieces) virtual_nodes.push_back(arc.size() - 1);
  }
  arc.back() = length;
  return arc;
}

}  // namespace

std::vector<double> sub_edge_cuts(double length, const EdgeSizeProfile& profile) {
  std::vector<double> cuts = {0.0};
  for (double s : profile.virtual_vertices)
    if (s > 0 && s < length) cuts.push_back(s);
  cuts.push_back(length);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  return cuts;
}

absl::StatusOr<BoundaryDiscretization> discretize_boundary(const Surface& surface, const Topology& topology,
                                                           const std::vector<Polyline3>& lines,
                                                           const std::vector<EdgeSizeProfile>& profiles,
                                                           const DiscretizeOptions& options,
                                                           const CancelToken* cancel) {
  if (profiles.size() != topology.edges.size() || lines.size() != topology.edges.size())
    return absl::InternalError("discretize_boundary: one size profile per edge is required");
  BoundaryDiscretization out;
  out.edges.resize(topology.edges.size());
  std::int64_t next_id = static_cast<std::int64_t>(topology.vertices.size());
  const std::vector<int> min_segments = min_segments_per_edge(topology, options.even_segments);
  for (std::size_t e = 0; e < topology.edges.size(); ++e) {
    if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    const TopoEdge& edge = topology.edges[e];
    const Polyline3& line = lines[e];
    const int budget = static_cast<int>(std::min<std::int64_t>(options.max_nodes - next_id, 1 << 30));
    if (budget < 1)
      return absl::ResourceExhaustedError(
          absl::StrFormat("the boundary needs more than %d nodes (the node limit)", options.max_nodes));
    EdgeDiscretization& d = out.edges[e];
    auto arc = place_edge_nodes(line.length(), profiles[e], min_segments[e], options.even_segments, budget,
                                d.virtual_vertex_nodes, cancel);
    if (!arc.ok())
      return absl::Status(arc.status().code(), absl::StrFormat("edge %d: %s", e, arc.status().message()));
    d.arc = std::move(*arc);
    const std::size_t n = d.arc.size();
    d.node_ids.resize(n);
    d.points.resize(n);
    d.node_ids.front() = edge.v0;
    d.node_ids.back() = edge.v1;
    d.points.front() = surface.nodes[edge.nodes.front()];
    d.points.back() = surface.nodes[edge.nodes.back()];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      d.node_ids[i] = next_id++;
      d.points[i] = line.point_at(d.arc[i]);
    }
    d.target.resize(n);
    for (std::size_t i = 0; i < n; ++i) d.target[i] = profiles[e].size(d.arc[i]);
  }
  out.node_count = next_id;
  return out;
}

void place_on_curves(const Topology& topology, const std::vector<Polyline3>& lines,
                     BoundaryDiscretization& boundary) {
  for (std::size_t e = 0; e < boundary.edges.size(); ++e) {
    EdgeDiscretization& d = boundary.edges[e];
    d.curve_points = d.points;
    if (topology.edges[e].seam) continue;
    for (std::size_t i = 1; i + 1 < d.points.size(); ++i) d.curve_points[i] = lines[e].curve_point_at(d.arc[i]);
  }
}

}  // namespace bicameral
