// File: triangle_adjacency.h
// Undirected edges of a triangle soup and the triangles that use each one,
// found once by sorting (no hash maps in the hot path).
#pragma once

#include <vector>

#include "core/mesh/surface.h"

namespace bicameral {

class TriangleAdjacency {
 public:
  struct Use {
    int triangle;  // index into Surface::triangles
    int corner;    // the edge runs from corner to corner + 1 (mod 3)
  };
  struct Edge {
    int a, b;               // node indices, a < b
    std::vector<Use> uses;  // every triangle that has this edge
  };

  explicit TriangleAdjacency(const Surface& surface);

  const std::vector<Edge>& edges() const { return edges_; }
  // Index into edges() of edge k (from corner k to k+1) of triangle t.
  int edge_of(int t, int k) const { return triangle_edges_[3 * t + k]; }
  // The triangle across edge k of t when exactly two triangles share it; else -1.
  int manifold_neighbor(int t, int k) const;

 private:
  std::vector<Edge> edges_;
  std::vector<int> triangle_edges_;
};

}  // namespace bicameral
