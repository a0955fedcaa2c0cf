// File: build_topology.cpp
// Faces from tags (or feature angle) split at creases, cut where they do not
// flatten and merged where they are narrow; feature segments where a face
// ends, vertices where segments stop continuing smoothly, edges as chains of
// segments between vertices, the oriented boundary loops of each face, and
// the groups of faces that make one output face each.
#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <unordered_map>

#include "absl/strings/str_format.h"
#include "core/mesh/status_macros.h"
#include "core/topology/cut_closed_faces.h"
#include "core/topology/face_regions.h"
#include "core/topology/merge_narrow_faces.h"
#include "core/topology/topology.h"
#include "core/topology/triangle_adjacency.h"

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;

// An undirected segment of the surface on which at least one face ends.
struct FeatureSegment {
  int a = -1, b = -1;      // node indices, a < b
  std::vector<int> faces;  // sorted face indices that end here
  bool seam = false;       // on a cut of a closed face
};

std::vector<FeatureSegment> feature_segments(const TriangleAdjacency& adj, const std::vector<int>& face,
                                             const std::vector<bool>& seam) {
  std::vector<FeatureSegment> out;
  for (std::size_t e = 0; e < adj.edges().size(); ++e) {
    const auto& edge = adj.edges()[e];
    // A face ends on this edge when it uses it exactly once.
    std::vector<int> users;
    for (const auto& use : edge.uses) users.push_back(face[use.triangle]);
    std::sort(users.begin(), users.end());
    FeatureSegment seg{edge.a, edge.b, {}, !seam.empty() && seam[e]};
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
// bounding faces, and sharp turns of the boundary. A hint on an edge that a
// merge removed (`vanished`) is not kept: its node is a vertex only where
// the boundary still branches or turns there.
std::vector<bool> find_vertex_nodes(const Surface& s, const std::vector<FeatureSegment>& segs,
                                    const std::vector<std::vector<int>>& node_segs, const std::vector<bool>& vanished,
                                    const TopologyOptions& options) {
  std::vector<bool> is_vertex(s.nodes.size(), false);
  for (int n : s.corner_hints) is_vertex[n] = !vanished[n];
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
    if (s0.faces != s1.faces || s0.seam != s1.seam) {
      is_vertex[n] = true;
      continue;
    }
    if (s0.seam) continue;  // a cut has no corners of its own: its kinks are the input's tessellation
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
    edge.seam = segs[first_seg].seam;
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

// The faces of the merged regions, in order of their first triangle; a
// merged face takes the id of its largest region.
void make_faces(const Surface& surface, const FaceRegions& regions, const std::vector<int>& set_of_region,
                Topology& topo) {
  const std::size_t nt = surface.triangles.size();
  std::vector<double> area(regions.count(), 0.0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = surface.triangles[t];
    area[regions.region_of_triangle[t]] +=
        (surface.nodes[tri[1]] - surface.nodes[tri[0]]).cross(surface.nodes[tri[2]] - surface.nodes[tri[0]]).norm();
  }
  std::vector<int> face_of_set(regions.count(), -1), largest(regions.count(), -1);
  for (std::size_t r = 0; r < regions.count(); ++r) {
    int& l = largest[set_of_region[r]];
    if (l < 0 || area[r] > area[l]) l = static_cast<int>(r);
  }
  topo.triangle_face.assign(nt, -1);
  topo.triangle_face_id.assign(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const int r = regions.region_of_triangle[t], set = set_of_region[r];
    if (face_of_set[set] < 0) {
      face_of_set[set] = static_cast<int>(topo.faces.size());
      topo.faces.emplace_back();
      topo.faces.back().id = regions.region_id[largest[set]];
    }
    topo.triangle_face[t] = face_of_set[set];
    topo.triangle_face_id[t] = regions.region_id[r];
    topo.faces[face_of_set[set]].triangles.push_back(static_cast<int>(t));
  }
}

// Faces that share a CAD face id are one group: they make one output face.
void make_groups(Topology& topo) {
  const int nf = static_cast<int>(topo.faces.size());
  std::vector<int> parent(nf);
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::unordered_map<int, int> first_face_of_id;
  std::vector<std::vector<int>> ids(nf);
  for (std::size_t t = 0; t < topo.triangle_face.size(); ++t) {
    const int f = topo.triangle_face[t], id = topo.triangle_face_id[t];
    auto [it, inserted] = first_face_of_id.emplace(id, f);
    const int a = root(f), b = root(it->second);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
    ids[f].push_back(id);
  }
  std::vector<int> group_of_root(nf, -1);
  topo.face_group.assign(nf, -1);
  for (int f = 0; f < nf; ++f) {
    int& g = group_of_root[root(f)];
    if (g < 0) {
      g = static_cast<int>(topo.groups.size());
      topo.groups.emplace_back();
    }
    topo.face_group[f] = g;
    FaceGroup& group = topo.groups[g];
    group.faces.push_back(f);
    group.face_ids.insert(group.face_ids.end(), ids[f].begin(), ids[f].end());
  }
  for (FaceGroup& group : topo.groups) {
    std::sort(group.face_ids.begin(), group.face_ids.end());
    group.face_ids.erase(std::unique(group.face_ids.begin(), group.face_ids.end()), group.face_ids.end());
  }
}

// Everything after the regions: merges, faces, edges, vertices, loops, groups.
// Each stage is O(n) or a sort: `cancel` is polled between them.
absl::StatusOr<Topology> build_from_regions(const Surface& surface, const TriangleAdjacency& adj,
                                            const FaceRegions& regions, const std::vector<bool>& seam,
                                            const TopologyOptions& options, const CancelToken* cancel) {
  Topology topo;
  make_faces(surface, regions, merge_narrow_regions(surface, adj, regions, options.small_feature_tolerance), topo);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  const std::vector<FeatureSegment> segs = feature_segments(adj, topo.triangle_face, seam);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  std::vector<std::vector<int>> node_segs(surface.nodes.size());
  for (std::size_t i = 0; i < segs.size(); ++i) {
    node_segs[segs[i].a].push_back(static_cast<int>(i));
    node_segs[segs[i].b].push_back(static_cast<int>(i));
  }
  // Nodes of edges between two CAD faces that a merge made one face.
  std::vector<bool> vanished(surface.nodes.size(), false);
  for (const auto& edge : adj.edges()) {
    if (edge.uses.size() != 2) continue;
    const int t = edge.uses[0].triangle, u = edge.uses[1].triangle;
    if (topo.triangle_face[t] == topo.triangle_face[u] && topo.triangle_face_id[t] != topo.triangle_face_id[u])
      vanished[edge.a] = vanished[edge.b] = true;
  }
  std::vector<bool> is_vertex = find_vertex_nodes(surface, segs, node_segs, vanished, options);
  // Hints that lie on no face boundary are not vertices of any edge.
  for (std::size_t n = 0; n < is_vertex.size(); ++n)
    if (node_segs[n].empty()) is_vertex[n] = false;
  std::vector<int> seg_edge;
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  chain_edges(segs, node_segs, is_vertex, topo, seg_edge);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  BICAMERAL_RETURN_IF_ERROR(build_face_loops(surface, segs, seg_edge, topo));
  make_groups(topo);
  return topo;
}

// Cuts in all: enough for a surface of genus 8, and a bound on the work.
constexpr int kMaxCuts = 16;

// Per adjacency edge: whether it runs along one of the cuts' node pairs.
std::vector<bool> seam_flags(const TriangleAdjacency& adj, std::vector<std::pair<int, int>> seams) {
  for (auto& [a, b] : seams)
    if (a > b) std::swap(a, b);
  std::sort(seams.begin(), seams.end());
  std::vector<bool> out(adj.edges().size(), false);
  for (std::size_t e = 0; e < out.size(); ++e)
    out[e] = std::binary_search(seams.begin(), seams.end(), std::make_pair(adj.edges()[e].a, adj.edges()[e].b));
  return out;
}

// The first region that does not flatten but a cut could help, or -1.
int region_to_cut(const Surface& s, const TriangleAdjacency& adj, const FaceRegions& regions) {
  const auto members = region_triangles(regions.region_of_triangle, regions.count());
  for (std::size_t r = 0; r < members.size(); ++r)
    if (region_shape(s, adj, members[r]).needs_cut()) return static_cast<int>(r);
  return -1;
}

}  // namespace

absl::StatusOr<Topology> build_topology(const Surface& surface, const TopologyOptions& options,
                                        const CancelToken* cancel) {
  const TriangleAdjacency adj(surface);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  const FaceRegions regions = face_regions(surface, adj, crease_edges(surface, adj, options.feature_angle_deg), {});
  return build_from_regions(surface, adj, regions, {}, options, cancel);
}

absl::StatusOr<Topology> build_cut_topology(Surface* surface, const TopologyOptions& options,
                                            const CancelToken* cancel) {
  auto adj = std::make_unique<TriangleAdjacency>(*surface);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  FaceRegions regions = face_regions(*surface, *adj, crease_edges(*surface, *adj, options.feature_angle_deg), {});
  int r = region_to_cut(*surface, *adj, regions);
  if (r < 0) return build_from_regions(*surface, *adj, regions, {}, options, cancel);

  Surface cut = *surface;
  if (cut.face_ids.empty()) {
    // The pieces keep the id their face was found with.
    cut.face_ids.resize(cut.triangles.size());
    for (std::size_t t = 0; t < cut.triangles.size(); ++t) cut.face_ids[t] = regions.region_id[regions.region_of_triangle[t]];
  }
  std::vector<std::pair<int, int>> seams;
  std::vector<bool> seam;
  for (int cuts = 0; r >= 0 && cuts < kMaxCuts; ++cuts) {
    BICAMERAL_RETURN_IF_ERROR(poll(cancel));
    const PlaneCut plane = cut_region(cut, region_triangles(regions.region_of_triangle, regions.count())[r], seams,
                                      options.cut_clearance);
    adj = std::make_unique<TriangleAdjacency>(cut);
    for (const auto& edge : adj->edges())
      if (edge.uses.size() == 2 && plane.side[edge.uses[0].triangle] * plane.side[edge.uses[1].triangle] < 0)
        seams.emplace_back(edge.a, edge.b);
    seam = seam_flags(*adj, seams);
    regions = face_regions(cut, *adj, crease_edges(cut, *adj, options.feature_angle_deg), seam);
    if (plane.positive == 0 || plane.negative == 0) break;  // the plane missed: leave the face to be refused
    r = region_to_cut(cut, *adj, regions);
  }
  *surface = std::move(cut);
  return build_from_regions(*surface, *adj, regions, seam, options, cancel);
}

}  // namespace bicameral
