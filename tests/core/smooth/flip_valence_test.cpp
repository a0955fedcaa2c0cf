// Valence flips: a lattice with one edge flipped (two nodes of 5 edges, two
// of 7) is flipped back, a regular lattice stays as it is, and an edge
// between two fixed nodes never flips.
#include "core/smooth/flip_valence.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "core/geom/predicates.h"

namespace bicameral {
namespace {

// Equilateral triangle lattice, n x n cells of two triangles, rows shifted.
TriMesh2 lattice(int n) {
  TriMesh2 m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.emplace_back(i + 0.5 * j, j * std::sqrt(3.0) / 2);
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      m.triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

// Flips the edge a-b in place (it must be shared by two triangles).
void flip(TriMesh2& m, int a, int b) {
  std::vector<int> tris;
  for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
    const auto& T = m.triangles[t];
    if (std::count(T.begin(), T.end(), a) && std::count(T.begin(), T.end(), b)) tris.push_back(t);
  }
  ASSERT_EQ(tris.size(), 2u);
  auto other = [&](int t) {
    for (int v : m.triangles[t])
      if (v != a && v != b) return v;
    return -1;
  };
  const int c = other(tris[0]), d = other(tris[1]);
  m.triangles[tris[0]] = {c, a, d};
  m.triangles[tris[1]] = {d, b, c};
  for (int t : tris) {
    auto& T = m.triangles[t];
    if (orient2d(m.points[T[0]], m.points[T[1]], m.points[T[2]]) != Orientation::kPositive) std::swap(T[1], T[2]);
  }
}

std::map<int, int> valence_histogram(const TriMesh2& m, const std::vector<bool>& interior) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++edges[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  std::vector<int> valence(m.points.size(), 0);
  for (const auto& [e, n] : edges) ++valence[e.first], ++valence[e.second];
  std::map<int, int> h;
  for (std::size_t v = 0; v < m.points.size(); ++v)
    if (interior[v]) ++h[valence[v]];
  return h;
}

std::vector<bool> interior_of(int n) {
  std::vector<bool> in((n + 1) * (n + 1), false);
  for (int j = 1; j < n; ++j)
    for (int i = 1; i < n; ++i) in[j * (n + 1) + i] = true;
  return in;
}

TEST(FlipValence, FlipsADislocationBack) {
  const int n = 6;
  TriMesh2 m = lattice(n);
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  flip(m, id(3, 2), id(2, 3));  // the shared diagonal of a cell in the middle
  const std::vector<bool> interior = interior_of(n);
  EXPECT_NE(valence_histogram(m, interior).count(7), 0u);
  std::vector<bool> fixed(m.points.size());
  for (std::size_t v = 0; v < fixed.size(); ++v) fixed[v] = !interior[v];
  const std::vector<bool> flipped = flip_towards_regular_valence(m, fixed, 35.0);
  EXPECT_EQ(valence_histogram(m, interior), (std::map<int, int>{{6, 25}}));
  EXPECT_EQ(std::count(flipped.begin(), flipped.end(), true), 4);
  for (const auto& t : m.triangles)
    EXPECT_EQ(orient2d(m.points[t[0]], m.points[t[1]], m.points[t[2]]), Orientation::kPositive);
}

TEST(FlipValence, ARegularLatticeIsAFixedPoint) {
  TriMesh2 m = lattice(5);
  const auto before = m.triangles;
  const std::vector<bool> flipped = flip_towards_regular_valence(m, std::vector<bool>(m.points.size(), false), 35.0);
  EXPECT_EQ(m.triangles, before);
  EXPECT_EQ(std::count(flipped.begin(), flipped.end(), true), 0);
}

TEST(FlipValence, NeverFlipsBetweenFixedNodes) {
  const int n = 6;
  const auto id = [n](int i, int j) { return j * (n + 1) + i; };
  TriMesh2 m = lattice(n);
  flip(m, id(3, 2), id(2, 3));
  std::vector<bool> fixed(m.points.size(), false);
  fixed[id(3, 3)] = fixed[id(2, 2)] = true;  // the dislocated edge now joins these two
  const auto before = m.triangles;
  flip_towards_regular_valence(m, fixed, 35.0);
  EXPECT_EQ(m.triangles, before);
}

}  // namespace
}  // namespace bicameral
