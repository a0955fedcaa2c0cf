// File: nested_dissection.cpp
// Work on an explicit stack of node ranges (no recursion): each range is
// split in place into [left part | right part | separator]; the parts are
// pushed, the separator is final. Every node is placed once per level, and
// the levels are O(log n), so the cost is O(n log n).
#include "core/flatten/nested_dissection.h"

#include <algorithm>

namespace bicameral {
namespace {

// Below this many nodes a range keeps its order: the dense tail of the
// factor is small either way.
constexpr int kLeafNodes = 16;

struct Graph {
  std::vector<int> start, next;  // CSR adjacency over all nodes
};

// Each triangle gives every node its two other nodes; rows are filled by a
// counting pass, then each short row is sorted and deduplicated.
Graph adjacency(std::size_t n, const std::vector<std::array<int, 3>>& triangles) {
  Graph g;
  std::vector<int> fill(n + 1, 0);
  for (const auto& t : triangles)
    for (int v : t) fill[v + 1] += 2;
  for (std::size_t i = 1; i <= n; ++i) fill[i] += fill[i - 1];
  std::vector<int> raw(fill[n]);
  std::vector<int> cursor(fill.begin(), fill.end() - 1);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      raw[cursor[t[k]]++] = t[(k + 1) % 3];
      raw[cursor[t[k]]++] = t[(k + 2) % 3];
    }
  g.start.assign(n + 1, 0);
  g.next.reserve(raw.size() / 2 + n);
  for (std::size_t v = 0; v < n; ++v) {
    std::sort(raw.begin() + fill[v], raw.begin() + fill[v + 1]);
    const auto last = std::unique(raw.begin() + fill[v], raw.begin() + fill[v + 1]);
    g.next.insert(g.next.end(), raw.begin() + fill[v], last);
    g.start[v + 1] = static_cast<int>(g.next.size());
  }
  return g;
}

}  // namespace

std::vector<int> nested_dissection(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
                                   const std::vector<bool>& eliminate) {
  const Graph g = adjacency(points.size(), triangles);
  std::vector<int> order;
  for (std::size_t v = 0; v < points.size(); ++v)
    if (eliminate[v]) order.push_back(static_cast<int>(v));
  // side[v]: the stamp of the right half v was last put in.
  std::vector<int> side(points.size(), -1);
  std::vector<std::pair<int, int>> stack = {{0, static_cast<int>(order.size())}};
  int stamp = 0;
  while (!stack.empty()) {  // each pop places at least one node for good, or splits a range in two smaller ones
    const auto [begin, end] = stack.back();
    stack.pop_back();
    if (end - begin <= kLeafNodes) continue;
    Eigen::AlignedBox3d box;
    for (int i = begin; i < end; ++i) box.extend(points[order[i]]);
    Eigen::Index axis;
    box.sizes().maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                     [&](int a, int b) { return points[a][axis] < points[b][axis]; });
    ++stamp;
    for (int i = mid; i < end; ++i) side[order[i]] = stamp;
    // Left nodes with a neighbour on the right: the separator, moved to the
    // end of the left part and then past the right part.
    auto touches_right = [&](int v) {
      for (int k = g.start[v]; k < g.start[v + 1]; ++k)
        if (side[g.next[k]] == stamp) return true;
      return false;
    };
    const int sep = static_cast<int>(std::stable_partition(order.begin() + begin, order.begin() + mid,
                                                           [&](int v) { return !touches_right(v); }) -
                                     order.begin());
    std::rotate(order.begin() + sep, order.begin() + mid, order.begin() + end);
    const int right_end = sep + (end - mid);
    stack.push_back({begin, sep});
    stack.push_back({sep, right_end});
  }
  return order;
}

}  // namespace bicameral
