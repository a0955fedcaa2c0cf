// File: flip_valence.cpp
// One sweep of valence flips (see flip_valence.h) over the mesh's edges,
// found by sorting half-edges.
#include "core/smooth/flip_valence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/geom/edge_key.h"
#include "core/geom/min_angle.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

struct HalfEdge {
  std::uint64_t key;  // (min node, max node)
  int triangle;
  int corner;  // the corner opposite the edge
};

// The half-edges in increasing key order: bucketed by their smaller node
// (counting sort), each bucket sorted by the larger one. The two halves of
// one edge may come in either order; the flip below treats them alike.
std::vector<HalfEdge> sorted_half_edges(const TriMesh2& m) {
  const std::size_t n = m.points.size();
  std::vector<int> start(n + 1, 0);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++start[std::min(t[(k + 1) % 3], t[(k + 2) % 3]) + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<HalfEdge> half(3 * m.triangles.size());
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = m.triangles[t][(k + 1) % 3], b = m.triangles[t][(k + 2) % 3];
      half[fill[std::min(a, b)]++] = {undirected_edge_key(a, b), static_cast<int>(t), k};
    }
  for (std::size_t v = 0; v < n; ++v)
    std::sort(half.begin() + start[v], half.begin() + start[v + 1],
              [](const HalfEdge& x, const HalfEdge& y) { return x.key < y.key; });
  return half;
}

}  // namespace

std::vector<bool> flip_towards_regular_valence(TriMesh2& m, const std::vector<bool>& fixed, double floor_deg,
                                               const CancelToken* cancel) {
  const std::size_t n = m.points.size();
  const auto stopped = [&](std::size_t i) { return cancel != nullptr && (i & 65535) == 65535 && !cancel->check().ok(); };
  const std::vector<HalfEdge> half = sorted_half_edges(m);
  // Edge counts, boundary nodes (on an edge with one triangle) and angle sums.
  std::vector<int> valence(n, 0);
  std::vector<char> boundary(n, 0);
  for (std::size_t i = 0; i < half.size();) {
    if (stopped(i)) return std::vector<bool>(n, false);
    std::size_t j = i + 1;
    while (j < half.size() && half[j].key == half[i].key) ++j;
    const int a = static_cast<int>(half[i].key >> 32), b = static_cast<int>(half[i].key & 0xffffffffu);
    ++valence[a], ++valence[b];
    if (j - i == 1) boundary[a] = boundary[b] = 1;
    i = j;
  }
  // Interior angle sums, needed at boundary nodes only.
  std::vector<double> angle(n, 0);
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    if (stopped(i)) return std::vector<bool>(n, false);
    const auto& t = m.triangles[i];
    for (int k = 0; k < 3; ++k) {
      if (!boundary[t[k]]) continue;
      const Vec2 u = m.points[t[(k + 1) % 3]] - m.points[t[k]], v = m.points[t[(k + 2) % 3]] - m.points[t[k]];
      angle[t[k]] += std::atan2(std::abs(u.x() * v.y() - u.y() * v.x()), u.dot(v));
    }
  }
  auto ideal = [&](int v) { return boundary[v] ? static_cast<int>(std::lround(angle[v] / (M_PI / 3))) + 1 : 6; };
  std::vector<char> touched(m.triangles.size(), 0);
  std::vector<bool> flipped(n, false);
  for (std::size_t i = 0; i + 1 < half.size(); ++i) {
    if (stopped(i)) break;
    // Interior manifold edges only: exactly two half-edges with this key.
    if (half[i].key != half[i + 1].key || (i > 0 && half[i - 1].key == half[i].key) ||
        (i + 2 < half.size() && half[i + 2].key == half[i].key))
      continue;
    const int t0 = half[i].triangle, t1 = half[i + 1].triangle;
    if (touched[t0] || touched[t1]) continue;
    const auto T0 = m.triangles[t0], T1 = m.triangles[t1];
    // T0 = (c, a, b) and T1 = (d, b, a), counter-clockwise.
    const int c = T0[half[i].corner], a = T0[(half[i].corner + 1) % 3], b = T0[(half[i].corner + 2) % 3];
    const int d = T1[half[i + 1].corner];
    if (fixed[a] && fixed[b]) continue;
    const Vec2 &pa = m.points[a], &pb = m.points[b], &pc = m.points[c], &pd = m.points[d];
    if (orient2d(pc, pa, pd) != Orientation::kPositive || orient2d(pd, pb, pc) != Orientation::kPositive) continue;
    auto dev = [&](int v, int delta) { return std::abs(valence[v] + delta - ideal(v)); };
    const int before_dev = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
    const int after_dev = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
    if (after_dev >= before_dev) continue;
    const double before = std::min(min_angle_deg(pc, pa, pb), min_angle_deg(pd, pb, pa));
    const double after = std::min(min_angle_deg(pc, pa, pd), min_angle_deg(pd, pb, pc));
    if (after < std::min(before, floor_deg)) continue;
    m.triangles[t0] = {c, a, d};
    m.triangles[t1] = {d, b, c};
    --valence[a], --valence[b], ++valence[c], ++valence[d];
    touched[t0] = touched[t1] = 1;
    flipped[a] = flipped[b] = flipped[c] = flipped[d] = true;
  }
  return flipped;
}

}  // namespace bicameral
