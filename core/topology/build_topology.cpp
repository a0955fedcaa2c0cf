// File: build_topology.cpp
// Faces from tags (or feature angle), feature segments where a face ends,
// vertices where segments stop continuing smoothly, edges as chains of
// segments between vertices, and the oriented boundary loops of each face.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "absl/strings/str_format.h"
#include "core/mesh/status_macros.h"
#include "core/topology/topology.h"
#include "core/topology/triangle_adjacency.h"

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 triangle_normal(const Surface& s, int t) {
  const auto& tri = s.triangles[t];
  return (s.nodes[tri[1]] - s.nodes[tri[0]]).cross(s.nodes[tri[2]] - s.nodes[tri[0]]).normalized();
}

// Face index of each triangle. With tags: one face per distinct id. Without:
// flood fill across manifold edges whose dihedral angle is small.
std::vector<int> assign_faces(const Surface& s, const TriangleAdjacency& adj,
                              const TopologyOptions& options, std::vector<int>* face_ids) {
  const int nt = static_cast<int>(s.triangles.size());
  std::vector<int> face(nt, -1);
  if (!s.face_ids.empty()) {
    std::unordered_map<int, int> index_of;
    for (int t = 0; t < nt; ++t) {
      auto [it, inserted] = index_of.emplace(s.face_ids[t], static_cast<int>(face_ids->size()));
      if (inserted) face_ids->push_back(s.face_ids[t]);
      face[t] = it->second;
    }
    return face;
  }
  const double cos_limit = std::cos(options.feature_angle_deg * kPi / 180.0);
  std::vector<int> stack;
  for (int seed = 0; seed < nt; ++seed) {
    if (face[seed] >= 0) continue;
    const int f = static_cast<int>(face_ids->size());
    face_ids->push_back(f + 1);
    face[seed] = f;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      const Vec3 n = triangle_normal(s, t);
      for (int k = 0; k < 3; ++k) {
        const int u = adj.manifold_neighbor(t, k);
        if (u < 0 || face[u] >= 0) continue;
        if (n.dot(triangle_normal(s, u)) < cos_limit) continue;
        face[u] = f;
        stack.push_back(u);
      }
    }
  }
  return face;
}

// An undirected segment of the surface on which at least one face ends.
struct FeatureSegment {
  int a = -1, b = -1;      // node indices, a < b
  std::vector<int> faces;  // sorted face indices that end here
};

std::vector<FeatureSegment> feature_segments(const TriangleAdjacency& adj, const std::vector<int>& face) {
  std::vector<FeatureSegment> out;
  for (const auto& edge : adj.edges()) {
    // A face ends on this edge when it uses it exactly once.
    std::vector<int> users;
    for (const auto& use : edge.uses) users.push_back(face[use.triangle]);
    std::sort(users.begin(), users.end());
    FeatureSegment seg{edge.a, edge.b, {}};
    for (std::size_t i = 0; i < users.size();) {
      std::size_t j = i;
      while (j < users.size() && users[j] == users[i]) ++j;
      if (j - i == 1) seg.faces.push_back(users[i]);
      i = j;
    }
    if (!seg.faces.empty()) out.push_back(std::move(seg));
  }
  return out;
}

// Nodes where an edge must end: CAD hints, branch points, changes of the
// bounding faces, and sharp turns of the boundary.
std::vector<bool> find_vertex_nodes(const Surface& s, const std::vector<FeatureSegment>& segs,
                                    const std::vector<std::vector<int>>& node_segs,
                                    const TopologyOptions& options) {
  std::vector<bool> is_vertex(s.nodes.size(), false);
  for (int n : s.corner_hints) is_vertex[n] = true;
  const double cos_corner = std::cos(options.corner_angle_deg * kPi / 180.0);
  for (std::size_t n = 0; n < node_segs.size(); ++n) {
    const auto& incident = node_segs[n];
    if (incident.empty()) continue;
    if (incident.size() != 2) {
      is_vertex[n] = true;
      continue;
    }
    const FeatureSegment& s0 = segs[incident[0]];
    const FeatureSegment& s1 = segs[incident[1]];
    if (s0.faces != s1.faces) {
      is_vertex[n] = true;
      continue;
    }
    const int p = s0.a == static_cast<int>(n) ? s0.b : s0.a;
    const int q = s1.a == static_cast<int>(n) ? s1.b : s1.a;
    const Vec3 d_in = (s.nodes[n] - s.nodes[p]).normalized();
    const Vec3 d_out = (s.nodes[q] - s.nodes[n]).normalized();
    if (d_in.dot(d_out) < cos_corner) is_vertex[n] = true;
  }
  return is_vertex;
}

// Chains feature segments into edges that run from vertex to vertex. A
// closed chain without any vertex gets one at its smallest node index.
void chain_edges(const std::vector<FeatureSegment>& segs, const std::vector<std::vector<int>>& node_segs,
                 std::vector<bool>& is_vertex, Topology& topo, std::vector<int>& seg_edge) {
  seg_edge.assign(segs.size(), -1);
  std::vector<int> vertex_of(is_vertex.size(), -1);
  auto vertex_index = [&](int node) {
    if (vertex_of[node] < 0) {
      vertex_of[node] = static_cast<int>(topo.vertices.size());
      topo.vertices.push_back({node, {}});
    }
    return vertex_of[node];
  };
  auto walk = [&](int start_node, int first_seg) {
    TopoEdge edge;
    edge.faces = segs[first_seg].faces;
    edge.nodes.push_back(start_node);
    const int e = static_cast<int>(topo.edges.size());
    int node = start_node, seg = first_seg;
    for (std::size_t guard = 0; guard <= segs.size(); ++guard) {
      seg_edge[seg] = e;
      node = segs[seg].a == node ? segs[seg].b : segs[seg].a;
      edge.nodes.push_back(node);
      if (is_vertex[node]) break;
      const auto& inc = node_segs[node];  // exactly two segments at a non-vertex node
      seg = inc[0] == seg ? inc[1] : inc[0];
      if (seg_edge[seg] >= 0) break;  // closed chain back at its start
    }
    edge.v0 = vertex_index(edge.nodes.front());
    edge.v1 = vertex_index(edge.nodes.back());
    topo.vertices[edge.v0].edges.push_back(e);
    if (edge.v1 != edge.v0) topo.vertices[edge.v1].edges.push_back(e);
    topo.edges.push_back(std::move(edge));
  };
  // Open chains first (from every vertex), then closed chains without one.
  for (std::size_t n = 0; n < node_segs.size(); ++n) {
    if (!is_vertex[n]) continue;
    for (int seg : node_segs[n])
      if (seg_edge[seg] < 0) walk(static_cast<int>(n), seg);
  }
  for (std::size_t seg = 0; seg < segs.size(); ++seg) {
    if (seg_edge[seg] >= 0) continue;
    const int start = std::min(segs[seg].a, segs[seg].b);
    is_vertex[start] = true;
    walk(start, node_segs[start][0]);
  }
}

// Boundary loops of each face from its boundary half-edges (the triangle
// edges it uses once, in triangle orientation), grouped into edge uses.
absl::Status build_face_loops(const Surface& s, const std::vector<FeatureSegment>& segs,
                              const std::vector<int>& seg_edge, Topology& topo) {
  std::unordered_map<std::uint64_t, int> seg_of;
  seg_of.reserve(segs.size() * 2);
  auto key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
  };
  for (std::size_t i = 0; i < segs.size(); ++i) seg_of[key(segs[i].a, segs[i].b)] = static_cast<int>(i);

  for (std::size_t f = 0; f < topo.faces.size(); ++f) {
    TopoFace& face = topo.faces[f];
    // Outgoing boundary half-edge per node of this face.
    std::unordered_map<int, int> next;
    for (int t : face.triangles) {
      for (int k = 0; k < 3; ++k) {
        const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
        auto it = seg_of.find(key(a, b));
        if (it == seg_of.end()) continue;
        const auto& fs = segs[it->second].faces;
        if (!std::binary_search(fs.begin(), fs.end(), static_cast<int>(f))) continue;
        if (!next.emplace(a, b).second)
          return absl::FailedPreconditionError(absl::StrFormat(
              "face %d: its boundary is pinched at node %d (two boundary loops touch there)", face.id, a));
      }
    }
    std::unordered_map<int, bool> visited;
    for (const auto& [start, unused] : next) {
      if (visited[start]) continue;
      // Walk the loop; start it at an edge end so that uses are whole edges.
      std::vector<int> loop_nodes;
      int n = start;
      for (std::size_t guard = 0; guard <= next.size() && !visited[n]; ++guard) {
        visited[n] = true;
        loop_nodes.push_back(n);
        auto it = next.find(n);
        if (it == next.end())
          return absl::FailedPreconditionError(absl::StrFormat("face %d: boundary is not closed at node %d", face.id, n));
        n = it->second;
      }
      const std::size_t m = loop_nodes.size();
      auto edge_of = [&](std::size_t i) { return seg_edge[seg_of[key(loop_nodes[i], loop_nodes[(i + 1) % m])]]; };
      auto at_edge_end = [&](std::size_t i) {
        const TopoEdge& edge = topo.edges[edge_of(i)];
        return loop_nodes[i] == edge.nodes.front() || loop_nodes[i] == edge.nodes.back();
      };
      std::size_t first = 0;
      while (first < m && !at_edge_end(first)) ++first;  // every loop has a vertex
      if (first == m) return absl::InternalError(absl::StrFormat("face %d: a boundary loop has no vertex", face.id));
      FaceLoop loop;
      for (std::size_t j = 0; j < m; ++j) {
        const std::size_t i = (first + j) % m;
        const int e = edge_of(i);
        const TopoEdge& edge = topo.edges[e];
        if (!at_edge_end(i)) continue;  // inside the use started at the edge's end
        // Direction: the second node of the polyline follows its first.
        const bool forward = loop_nodes[i] == edge.nodes.front() &&
                             loop_nodes[(i + 1) % m] == edge.nodes[1];
        loop.uses.push_back({e, forward});
      }
      face.loops.push_back(std::move(loop));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<Topology> build_topology(const Surface& surface, const TopologyOptions& options,
                                        const CancelToken* cancel) {
  // Each stage is O(n) or a sort: polled between them.
  const auto poll = [&] { return cancel != nullptr ? cancel->check() : absl::OkStatus(); };
  Topology topo;
  const TriangleAdjacency adj(surface);
  BICAMERAL_RETURN_IF_ERROR(poll());
  std::vector<int> face_ids;
  topo.triangle_face = assign_faces(surface, adj, options, &face_ids);
  BICAMERAL_RETURN_IF_ERROR(poll());
  topo.faces.resize(face_ids.size());
  for (std::size_t f = 0; f < face_ids.size(); ++f) topo.faces[f].id = face_ids[f];
  for (std::size_t t = 0; t < topo.triangle_face.size(); ++t)
    topo.faces[topo.triangle_face[t]].triangles.push_back(static_cast<int>(t));

  BICAMERAL_RETURN_IF_ERROR(poll());
  const std::vector<FeatureSegment> segs = feature_segments(adj, topo.triangle_face);
  BICAMERAL_RETURN_IF_ERROR(poll());
  std::vector<std::vector<int>> node_segs(surface.nodes.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    node_segs[segs[i].a].push_back(static_cast<int>(i));
    node_segs[segs[i].b].push_back(static_cast<int>(i));
  }
  std::vector<bool> is_vertex = find_vertex_nodes(surface, segs, node_segs, options);
  // Hints that lie on no face boundary are not vertices of any edge.
  for (std::size_t n = 0; n < is_vertex.size(); ++n)
    if (node_segs[n].empty()) is_vertex[n] = false;
  std::vector<int> seg_edge;
  BICAMERAL_RETURN_IF_ERROR(poll());
  chain_edges(segs, node_segs, is_vertex, topo, seg_edge);
  BICAMERAL_RETURN_IF_ERROR(poll());
  BICAMERAL_RETURN_IF_ERROR(build_face_loops(surface, segs, seg_edge, topo));
  return topo;
}

}  // namespace bicameral
