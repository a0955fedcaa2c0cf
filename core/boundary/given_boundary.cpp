// File: given_boundary.cpp
#include "core/boundary/given_boundary.h"

#include <cmath>
#include <string>

#include "absl/strings/str_format.h"

namespace bicameral {
namespace {

double bounding_box_diagonal(const Surface& surface) {
  if (surface.nodes.empty()) return 0;
  Vec3 lo = surface.nodes.front(), hi = lo;
  for (const Vec3& p : surface.nodes) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return (hi - lo).norm();
}

absl::Status bad(const std::string& field, const std::string& what) {
  return absl::InvalidArgumentError(absl::StrFormat("%s %s", field, what));
}

absl::Status check_edge(const EdgeDiscretization& d, const TopoEdge& edge, const Surface& surface,
                        const Polyline3& line, const std::vector<double>& cuts, bool even_segments, double tol,
                        const std::string& at) {
  const std::size_t n = d.node_ids.size();
  if (n < 2) return bad(at + ".node_ids", absl::StrFormat("has %d nodes, an edge needs at least 2", n));
  if (d.points.size() != n) return bad(at + ".coordinates", absl::StrFormat("has %d nodes, node_ids %d", d.points.size(), n));
  if (d.arc.size() != n) return bad(at + ".arc_lengths", absl::StrFormat("has %d values, node_ids %d", d.arc.size(), n));
  if (d.target.size() != n)
    return bad(at + ".target_sizes", absl::StrFormat("has %d values, node_ids %d", d.target.size(), n));
  if (d.node_ids.front() != edge.v0 || d.node_ids.back() != edge.v1)
    return bad(at + ".node_ids", absl::StrFormat("runs from %d to %d, the edge's vertices are %d and %d",
                                                 d.node_ids.front(), d.node_ids.back(), edge.v0, edge.v1));
  if (std::abs(d.arc.front()) > tol || std::abs(d.arc.back() - line.length()) > tol)
    return bad(at + ".arc_lengths", absl::StrFormat("run from %.17g to %.17g, the edge is %.17g long", d.arc.front(),
                                                    d.arc.back(), line.length()));
  for (std::size_t i = 0; i < n; ++i) {
    const std::string node = absl::StrFormat("%s.coordinates[%d]", at, i);
    if (i > 0 && !(d.arc[i] > d.arc[i - 1]))
      return bad(absl::StrFormat("%s.arc_lengths[%d]", at, i),
                 absl::StrFormat("= %.17g does not increase (previous %.17g)", d.arc[i], d.arc[i - 1]));
    if (!d.points[i].allFinite()) return bad(node, "is not finite");
    const Vec3 expected = i == 0       ? surface.nodes[edge.nodes.front()]
                          : i + 1 == n ? surface.nodes[edge.nodes.back()]
                                       : line.point_at(d.arc[i]);
    const double off = (d.points[i] - expected).norm();
    if (!(off <= tol))
      return bad(node, absl::StrFormat("is %.3g away from the edge at its arc length %.17g", off, d.arc[i]));
    if (!(d.target[i] > 0) || !std::isfinite(d.target[i]))
      return bad(absl::StrFormat("%s.target_sizes[%d]", at, i), absl::StrFormat("must be finite and > 0 (got %g)", d.target[i]));
  }
  // One node on each virtual vertex, the sub-edges between them even for quads.
  const std::size_t vv = cuts.size() - 2;
  if (d.virtual_vertex_nodes.size() != vv)
    return bad(at + ".virtual_vertex_nodes",
               absl::StrFormat("has %d nodes, the edge has %d virtual vertices", d.virtual_vertex_nodes.size(), vv));
  std::size_t previous = 0;
  for (std::size_t k = 0; k <= vv; ++k) {
    const std::size_t node = k < vv ? d.virtual_vertex_nodes[k] : n - 1;
    const std::string field = absl::StrFormat("%s.virtual_vertex_nodes[%d]", at, k);
    if (k < vv && !(node > previous && node + 1 < n))
      return bad(field, absl::StrFormat("= %d is not an interior node after %d", node, previous));
    if (k < vv && std::abs(d.arc[node] - cuts[k + 1]) > tol)
      return bad(field, absl::StrFormat("is at arc length %.17g, the virtual vertex at %.17g", d.arc[node], cuts[k + 1]));
    if (even_segments && (node - previous) % 2 != 0)
      return bad(at + ".node_ids", absl::StrFormat("has %d segments between nodes %d and %d: quads need an even count",
                                                   node - previous, previous, node));
    previous = node;
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status check_given_boundary(const BoundaryDiscretization& given, const Surface& surface,
                                  const Topology& topology, const std::vector<Polyline3>& lines,
                                  const std::vector<std::vector<double>>& cuts, bool even_segments,
                                  const std::string& path) {
  if (given.edges.size() != topology.edges.size())
    return bad(path + ".edges", absl::StrFormat("has %d edges, the surface has %d", given.edges.size(),
                                                topology.edges.size()));
  const double tol = 1e-9 * std::max(bounding_box_diagonal(surface), 1e-300);
  const auto vertices = static_cast<std::int64_t>(topology.vertices.size());
  std::int64_t interior = 0;
  for (const EdgeDiscretization& d : given.edges) interior += static_cast<std::int64_t>(std::max<std::size_t>(d.node_ids.size(), 2)) - 2;
  if (given.node_count != vertices + interior)
    return bad(path + ".boundary_node_count",
               absl::StrFormat("= %d, the edges have %d vertex and %d interior nodes", given.node_count, vertices, interior));
  std::vector<bool> seen(static_cast<std::size_t>(interior), false);
  for (std::size_t e = 0; e < given.edges.size(); ++e) {
    const std::string at = absl::StrFormat("%s.edges[%d]", path, e);
    const EdgeDiscretization& d = given.edges[e];
    if (auto st = check_edge(d, topology.edges[e], surface, lines[e], cuts[e], even_segments, tol, at); !st.ok())
      return st;
    for (std::size_t i = 1; i + 1 < d.node_ids.size(); ++i) {
      const std::int64_t id = d.node_ids[i];
      const std::string field = absl::StrFormat("%s.node_ids[%d]", at, i);
      if (id < vertices || id >= given.node_count)
        return bad(field, absl::StrFormat("= %d is outside the interior ids [%d, %d)", id, vertices, given.node_count));
      if (seen[static_cast<std::size_t>(id - vertices)]) return bad(field, absl::StrFormat("= %d is used twice", id));
      seen[static_cast<std::size_t>(id - vertices)] = true;
    }
  }
  return absl::OkStatus();
}

}  // namespace bicameral
