// File: triangle_adjacency.cpp
#include "core/topology/triangle_adjacency.h"

#include <algorithm>
#include <tuple>

namespace bicameral {

TriangleAdjacency::TriangleAdjacency(const Surface& surface) {
  const int nt = static_cast<int>(surface.triangles.size());
  struct HalfEdge {
    int a, b, triangle, corner;
  };
  std::vector<HalfEdge> half(3 * static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      int a = surface.triangles[t][k], b = surface.triangles[t][(k + 1) % 3];
      if (a > b) std::swap(a, b);
      half[3 * t + k] = {a, b, t, k};
    }
  }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.a, x.b, x.triangle) < std::tie(y.a, y.b, y.triangle);
  });
  triangle_edges_.assign(half.size(), -1);
  for (std::size_t i = 0; i < half.size();) {
    Edge edge{half[i].a, half[i].b, {}};
    const int index = static_cast<int>(edges_.size());
    std::size_t j = i;
    for (; j < half.size() && half[j].a == half[i].a && half[j].b == half[i].b; ++j) {
      edge.uses.push_back({half[j].triangle, half[j].corner});
      triangle_edges_[3 * half[j].triangle + half[j].corner] = index;
    }
    edges_.push_back(std::move(edge));
    i = j;
  }
}

int TriangleAdjacency::manifold_neighbor(int t, int k) const {
  const Edge& edge = edges_[edge_of(t, k)];
  if (edge.uses.size() != 2) return -1;
  return edge.uses[0].triangle == t ? edge.uses[1].triangle : edge.uses[0].triangle;
}

}  // namespace bicameral
