// File: triangulation_test.cpp
// Bowyer-Watson insertion, walking and flips of Triangulation.
#include "core/front/triangulation.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace bicameral {
namespace {

// Two triangles covering [0, 1]^2 (no constraint).
Triangulation unit_square() {
  Triangulation tri;
  const int a = tri.add_vertex({0, 0}), b = tri.add_vertex({1, 0});
  const int c = tri.add_vertex({1, 1}), d = tri.add_vertex({0, 1});
  const int t0 = tri.add_triangle(a, b, c), t1 = tri.add_triangle(a, c, d);
  tri.set_neighbor(t0, 1, t1);
  tri.set_neighbor(t1, 2, t0);
  return tri;
}

// Empty if adjacency is symmetric, every triangle is counter-clockwise and
// (if `delaunay`) every interior edge is locally Delaunay.
std::string check(const Triangulation& tri, bool delaunay) {
  for (int t = 0; t < tri.num_slots(); ++t) {
    if (!tri.alive(t)) continue;
    const auto& tr = tri.tri(t);
    if (orient2d(tri.point(tr.v[0]), tri.point(tr.v[1]), tri.point(tr.v[2])) != Orientation::kPositive)
      return "triangle not counter-clockwise";
    for (int i = 0; i < 3; ++i) {
      const int u = tr.n[i];
      if (u < 0) continue;
      const int j = tri.edge_to(u, t);
      if (j < 0) return "neighbour does not point back";
      if (tri.vertex(u, (j + 1) % 3) != tr.v[(i + 2) % 3] || tri.vertex(u, (j + 2) % 3) != tr.v[(i + 1) % 3])
        return "neighbours disagree on the shared edge";
      if (delaunay && incircle(tri.point(tr.v[0]), tri.point(tr.v[1]), tri.point(tr.v[2]), tri.point(tri.vertex(u, j))) ==
                          Orientation::kPositive)
        return "edge not locally Delaunay";
    }
  }
  for (int v = 0; v < tri.num_vertices(); ++v) {
    const int t = tri.vertex_triangle(v);
    if (t >= 0 && (!tri.alive(t) || tri.index_of(t, v) < 0)) return "stale vertex triangle";
  }
  return "";
}

TEST(Triangulation, RandomInsertionsStayDelaunay) {
  Triangulation tri = unit_square();
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.001, 0.999);
  int hint = 0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 p(u(rng), u(rng));
    const auto loc = tri.locate(p, hint, 100000);
    ASSERT_EQ(loc.kind, Triangulation::LocateKind::kInside);
    const int v = tri.add_vertex(p);
    ASSERT_TRUE(tri.insert_vertex(v, loc.tri));
    hint = tri.created().front();
  }
  EXPECT_EQ(check(tri, true), "");
  int alive = 0;
  for (int t = 0; t < tri.num_slots(); ++t) alive += tri.alive(t);
  // Euler: a triangulated square with n interior points has 2n + 2 triangles.
  EXPECT_EQ(alive, 2 * 3000 + 2);
}

TEST(Triangulation, GridPointsWithExactTiesStayValid) {
  // A lattice: many cocircular quadruples (incircle == 0) and collinear
  // triples; insertion must neither fail nor break the structure.
  Triangulation tri = unit_square();
  int hint = 0;
  for (int i = 1; i < 16; ++i) {
    for (int j = 1; j < 16; ++j) {
      const Vec2 p(i / 16.0, j / 16.0);
      const auto loc = tri.locate(p, hint, 100000);
      ASSERT_EQ(loc.kind, Triangulation::LocateKind::kInside);
      const int v = tri.add_vertex(p);
      ASSERT_TRUE(tri.insert_vertex(v, loc.tri)) << i << " " << j;
      hint = tri.created().front();
    }
  }
  EXPECT_EQ(check(tri, true), "");
}

TEST(Triangulation, InsertionOnAVertexIsRefusedAndChangesNothing) {
  Triangulation tri = unit_square();
  const int v = tri.add_vertex({1, 1});  // same place as vertex 2
  const auto loc = tri.locate(tri.point(v), 0, 100);
  ASSERT_EQ(loc.kind, Triangulation::LocateKind::kInside);
  EXPECT_FALSE(tri.insert_vertex(v, loc.tri));
  tri.pop_vertex();
  EXPECT_EQ(check(tri, false), "");
  EXPECT_EQ(tri.vertex(0, 0), 0);
  EXPECT_EQ(tri.vertex(1, 2), 3);
}

TEST(Triangulation, ConstrainedEdgeStopsTheCavityAndRefusesPointsOnIt) {
  Triangulation tri = unit_square();
  tri.set_constrained(0, 1, true);  // the diagonal (0,0)-(1,1)
  EXPECT_TRUE(tri.constrained(1, 2));
  // A point on the diagonal would split the constrained edge: refused.
  const int v = tri.add_vertex({0.5, 0.5});
  EXPECT_FALSE(tri.insert_vertex(v, 0));
  tri.pop_vertex();
  // A point next to it: the cavity stays on its side of the diagonal.
  const int w = tri.add_vertex({0.6, 0.4});
  ASSERT_TRUE(tri.insert_vertex(w, 0));
  EXPECT_EQ(tri.created().size(), 3u);
  EXPECT_EQ(check(tri, false), "");
  int t, i;
  ASSERT_TRUE(tri.find_edge(0, 2, &t, &i));
  EXPECT_TRUE(tri.constrained(t, i));
}

TEST(Triangulation, WalkReportsPointsOutsideTheHull) {
  Triangulation tri = unit_square();
  const auto loc = tri.locate({2.0, 0.5}, 1, 100);
  EXPECT_EQ(loc.kind, Triangulation::LocateKind::kOutside);
  EXPECT_LT(tri.neighbor(loc.tri, loc.edge), 0);
}

TEST(Triangulation, FlipSwapsTheDiagonalAndKeepsAdjacency) {
  Triangulation tri = unit_square();
  ASSERT_TRUE(tri.flippable(0, 1));
  ASSERT_TRUE(tri.flip(0, 1));
  EXPECT_EQ(check(tri, false), "");
  int t, i;
  EXPECT_TRUE(tri.find_edge(1, 3, &t, &i));
  EXPECT_FALSE(tri.find_edge(0, 2, &t, &i));
  // A constrained edge is never flipped.
  ASSERT_TRUE(tri.find_edge(1, 3, &t, &i));
  tri.set_constrained(t, i, true);
  EXPECT_FALSE(tri.flip(t, i));
}

TEST(Triangulation, MakeDelaunayRepairsAFlippedSquare) {
  // A thin rhombus whose short diagonal is the Delaunay one.
  Triangulation tri;
  const int a = tri.add_vertex({0, 0}), b = tri.add_vertex({2, -0.3});
  const int c = tri.add_vertex({4, 0}), d = tri.add_vertex({2, 0.3});
  const int t0 = tri.add_triangle(a, b, c), t1 = tri.add_triangle(a, c, d);
  tri.set_neighbor(t0, 1, t1);
  tri.set_neighbor(t1, 2, t0);
  ASSERT_TRUE(tri.make_delaunay());
  EXPECT_EQ(check(tri, true), "");
  int t, i;
  EXPECT_TRUE(tri.find_edge(b, d, &t, &i));
}

TEST(Triangulation, MinAngleSine) {
  EXPECT_NEAR(Triangulation::min_angle_sine({0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}), std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(Triangulation::min_angle_sine({0, 0}, {1, 0}, {0, 1}), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(Triangulation::min_angle_sine({0, 0}, {1, 0}, {2, 0}), 0.0);
}

}  // namespace
}  // namespace bicameral
