// File: face_regions.cpp
// Fold measures per edge, the fillet test over the folds beside each sharp
// edge, the flood fill, and the Euler count of a region.
#include "core/topology/face_regions.h"

#include <algorithm>
#include <cmath>

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Folds of one fillet band run within this angle of each other.
const double kCosParallel = std::cos(30.0 * kPi / 180.0);
// A fold beside a sharp edge counts as part of its band from this share of its bend.
constexpr double kBandShare = 1.0 / 3.0;
// Folds of a coarse fillet (2 segments per quarter circle: 45 degrees) are
// no sharper than this; sharper parallel folds are the corners of a prism.
const double kMaxFilletFold = 50.0 * kPi / 180.0;

Vec3 triangle_normal(const Surface& s, int t) {
  const auto& tri = s.triangles[t];
  return (s.nodes[tri[1]] - s.nodes[tri[0]]).cross(s.nodes[tri[2]] - s.nodes[tri[0]]).normalized();
}

// The bend across one manifold, consistently oriented edge.
struct Fold {
  bool valid = false;
  double cos_angle = 1;  // of the two triangles' normals
  double angle = 0;      // radians
  int sense = 0;         // +1 convex, -1 concave (seen along the outward normals)
  Vec3 direction = Vec3::Zero();
  int apex[2] = {-1, -1};  // the node opposite the edge in each triangle
};

std::vector<Fold> edge_folds(const Surface& s, const TriangleAdjacency& adj) {
  std::vector<Fold> folds(adj.edges().size());
  for (std::size_t e = 0; e < folds.size(); ++e) {
    const TriangleAdjacency::Edge& edge = adj.edges()[e];
    if (edge.uses.size() != 2) continue;
    const auto& u0 = edge.uses[0];
    const auto& u1 = edge.uses[1];
    const auto& t0 = s.triangles[u0.triangle];
    const auto& t1 = s.triangles[u1.triangle];
    const bool forward0 = t0[u0.corner] == edge.a, forward1 = t1[u1.corner] == edge.a;
    if (forward0 == forward1) continue;  // the two triangles disagree on orientation
    // left: the triangle in which the edge runs a -> b.
    const int left = forward0 ? u0.triangle : u1.triangle, right = forward0 ? u1.triangle : u0.triangle;
    Fold& f = folds[e];
    f.valid = true;
    const Vec3 nl = triangle_normal(s, left), nr = triangle_normal(s, right);
    f.cos_angle = nl.dot(nr);
    f.angle = std::acos(std::clamp(f.cos_angle, -1.0, 1.0));
    f.direction = (s.nodes[edge.b] - s.nodes[edge.a]).normalized();
    f.sense = nl.cross(nr).dot(f.direction) >= 0 ? 1 : -1;
    for (int k = 0; k < 2; ++k) {
      const auto& use = edge.uses[k];
      f.apex[k] = s.triangles[use.triangle][(use.corner + 2) % 3];
    }
  }
  return folds;
}

// Edges of the adjacency at each node, as a compressed list.
struct NodeEdges {
  std::vector<int> start, edges;
  NodeEdges(std::size_t nodes, const TriangleAdjacency& adj) : start(nodes + 1, 0) {
    for (const auto& e : adj.edges()) ++start[e.a + 1], ++start[e.b + 1];
    for (std::size_t n = 0; n < nodes; ++n) start[n + 1] += start[n];
    edges.resize(start[nodes]);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < adj.edges().size(); ++i) {
      edges[fill[adj.edges()[i].a]++] = static_cast<int>(i);
      edges[fill[adj.edges()[i].b]++] = static_cast<int>(i);
    }
  }
};

// Folds of e's band across its triangle k: edges at that triangle's apex
// (not at e's own nodes: those continue e's line) of the same sense, about
// parallel, bending at least kBandShare as much.
std::vector<int> band_neighbours(int e, int k, const TriangleAdjacency& adj, const std::vector<Fold>& folds,
                                 const NodeEdges& at) {
  std::vector<int> out;
  const Fold& f = folds[e];
  const auto& edge = adj.edges()[e];
  const int apex = f.apex[k];
  for (int i = at.start[apex]; i < at.start[apex + 1]; ++i) {
    const int g = at.edges[i];
    const auto& other = adj.edges()[g];
    if (other.a == edge.a || other.a == edge.b || other.b == edge.a || other.b == edge.b) continue;
    const Fold& h = folds[g];
    if (!h.valid || h.sense != f.sense || h.angle < kBandShare * f.angle || h.angle > kMaxFilletFold) continue;
    if (std::abs(h.direction.dot(f.direction)) < kCosParallel) continue;
    out.push_back(g);
  }
  return out;
}

}  // namespace

std::vector<bool> crease_edges(const Surface& surface, const TriangleAdjacency& adj, double feature_angle_deg) {
  const std::vector<Fold> folds = edge_folds(surface, adj);
  const double cos_limit = std::cos(feature_angle_deg * kPi / 180.0);
  std::vector<int> sharp;
  for (std::size_t e = 0; e < folds.size(); ++e)
    if (folds[e].valid && folds[e].cos_angle < cos_limit) sharp.push_back(static_cast<int>(e));
  std::vector<bool> crease(folds.size(), false);
  if (sharp.empty()) return crease;
  const NodeEdges at(surface.nodes.size(), adj);
  // Band folds on both sides: the middle of a band.
  std::vector<char> middle(folds.size(), 0);
  std::vector<std::vector<int>> beside(sharp.size());
  for (std::size_t i = 0; i < sharp.size(); ++i) {
    const int e = sharp[i];
    if (folds[e].angle > kMaxFilletFold) continue;
    const std::vector<int> side0 = band_neighbours(e, 0, adj, folds, at);
    const std::vector<int> side1 = band_neighbours(e, 1, adj, folds, at);
    middle[e] = !side0.empty() && !side1.empty();
    beside[i] = side0;
    beside[i].insert(beside[i].end(), side1.begin(), side1.end());
  }
  for (std::size_t i = 0; i < sharp.size(); ++i) {
    const int e = sharp[i];
    bool fillet = middle[e] != 0 && folds[e].angle <= kMaxFilletFold;
    for (int g : beside[i]) fillet = fillet || (middle[g] && folds[g].angle >= folds[e].angle);
    crease[e] = !fillet;
  }
  return crease;
}

FaceRegions face_regions(const Surface& s, const TriangleAdjacency& adj, const std::vector<bool>& crease,
                         const std::vector<bool>& seam) {
  const int nt = static_cast<int>(s.triangles.size());
  const bool tagged = !s.face_ids.empty();
  FaceRegions out;
  out.region_of_triangle.assign(nt, -1);
  std::vector<int> stack;
  for (int seed = 0; seed < nt; ++seed) {
    if (out.region_of_triangle[seed] >= 0) continue;
    const int r = static_cast<int>(out.region_id.size());
    out.region_id.push_back(tagged ? s.face_ids[seed] : r + 1);
    out.region_of_triangle[seed] = r;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int u = adj.manifold_neighbor(t, k);
        if (u < 0 || out.region_of_triangle[u] >= 0) continue;
        if (tagged && s.face_ids[u] != s.face_ids[t]) continue;
        const int e = adj.edge_of(t, k);
        if (crease[e] || (!seam.empty() && seam[e])) continue;
        out.region_of_triangle[u] = r;
        stack.push_back(u);
      }
    }
  }
  return out;
}

std::vector<std::vector<int>> region_triangles(const std::vector<int>& region_of_triangle, std::size_t regions) {
  std::vector<std::vector<int>> out(regions);
  for (std::size_t t = 0; t < region_of_triangle.size(); ++t) out[region_of_triangle[t]].push_back(static_cast<int>(t));
  return out;
}

RegionShape region_shape(const Surface& s, const TriangleAdjacency& adj, const std::vector<int>& triangles) {
  RegionShape shape;
  std::vector<char> in(s.triangles.size(), 0);
  for (int t : triangles) in[t] = 1;
  std::vector<int> nodes, edges;
  std::vector<std::pair<int, int>> boundary;  // directed half-edges with the set on their left
  for (int t : triangles)
    for (int k = 0; k < 3; ++k) {
      nodes.push_back(s.triangles[t][k]);
      const int e = adj.edge_of(t, k);
      edges.push_back(e);
      int uses = 0;
      for (const auto& use : adj.edges()[e].uses) uses += in[use.triangle];
      if (uses > 2) shape.manifold = false;
      if (uses == 1) boundary.emplace_back(s.triangles[t][k], s.triangles[t][(k + 1) % 3]);
    }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  shape.euler = static_cast<long long>(nodes.size()) - static_cast<long long>(edges.size()) +
                static_cast<long long>(triangles.size());
  // Boundary loops: follow each half-edge to the one leaving its head.
  std::sort(boundary.begin(), boundary.end());
  for (std::size_t i = 1; i < boundary.size(); ++i)
    if (boundary[i].first == boundary[i - 1].first) shape.manifold = false;  // pinched
  if (!shape.manifold) return shape;
  std::vector<char> seen(boundary.size(), 0);
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    if (seen[i]) continue;
    ++shape.boundary_loops;
    for (std::size_t j = i; !seen[j];) {
      seen[j] = 1;
      const auto it = std::lower_bound(boundary.begin(), boundary.end(), std::make_pair(boundary[j].second, -1));
      if (it == boundary.end() || it->first != boundary[j].second) {
        shape.manifold = false;  // an open boundary chain: not a surface's boundary
        return shape;
      }
      j = static_cast<std::size_t>(it - boundary.begin());
    }
  }
  return shape;
}

}  // namespace bicameral
