// Short-edge collapses: a node crowded next to the centre of a hexagon is
// merged with it (the mesh stays valid, the short edge is gone), a free
// node next to a fixed one moves onto it, an edge between two fixed nodes
// or on the mesh's border never collapses, and bad arguments are rejected.
#include "core/smooth/collapse_short_edges.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geom/min_angle.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

// A regular hexagon of radius 1 (nodes 0..5, fixed) around node 6, with
// node 7 at `extra` inside triangle (6, 0, 1), which it splits in three.
TriMesh2 crowded_hexagon(const Vec2& extra) {
  TriMesh2 m;
  for (int i = 0; i < 6; ++i) m.points.emplace_back(std::cos(M_PI / 3 * i), std::sin(M_PI / 3 * i));
  m.points.emplace_back(0, 0);
  m.points.push_back(extra);
  for (int i = 1; i < 6; ++i) m.triangles.push_back({6, i, (i + 1) % 6});
  m.triangles.push_back({6, 0, 7});
  m.triangles.push_back({7, 0, 1});
  m.triangles.push_back({7, 1, 6});
  return m;
}

void expect_valid(const TriMesh2& m) {
  for (const auto& t : m.triangles) {
    for (int v : t) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, static_cast<int>(m.points.size()));
    }
    EXPECT_EQ(orient2d(m.points[t[0]], m.points[t[1]], m.points[t[2]]), Orientation::kPositive);
  }
}

double area(const TriMesh2& m) {
  double a = 0;
  for (const auto& t : m.triangles) a += signed_area2(m.points[t[0]], m.points[t[1]], m.points[t[2]]);
  return a / 2;
}

TEST(CollapseShortEdges, TwoFreeNodesMeetAndTheHexagonIsRegularAgain) {
  TriMesh2 m = crowded_hexagon({0.15, 0.08});
  std::vector<bool> fixed = {true, true, true, true, true, true, false, false};
  const double a0 = area(m);
  auto r = collapse_short_edges(m, fixed, UniformSizeField2(1.0), 40.0);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->collapsed, 1);
  ASSERT_EQ(m.points.size(), 7u);
  ASSERT_EQ(m.triangles.size(), 6u);
  ASSERT_EQ(fixed.size(), 7u);
  EXPECT_FALSE(fixed[6]);
  expect_valid(m);
  EXPECT_NEAR(area(m), a0, 1e-12);
  // The best place is where the centre was: six equilateral triangles again.
  EXPECT_NEAR(m.points[6].norm(), 0.0, 1e-12);
  for (const auto& t : m.triangles) EXPECT_NEAR(min_angle_deg(m.points[t[0]], m.points[t[1]], m.points[t[2]]), 60, 1e-9);
  ASSERT_EQ(r->touched.size(), 7u);
  EXPECT_TRUE(r->touched[6]);
}

TEST(CollapseShortEdges, AFreeNodeMovesOntoAFixedOne) {
  // Node 7 free and 0.2 from fixed node 0: it disappears into node 0.
  TriMesh2 m = crowded_hexagon({0.8, 0.05});
  std::vector<bool> fixed = {true, true, true, true, true, true, true, false};
  auto r = collapse_short_edges(m, fixed, UniformSizeField2(1.0), 40.0);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_EQ(r->collapsed, 1);
  ASSERT_EQ(m.points.size(), 7u);
  expect_valid(m);
  EXPECT_EQ(m.points[0], Vec2(1, 0));  // fixed nodes keep their place and index
  EXPECT_EQ(m.points[6], Vec2(0, 0));
}

TEST(CollapseShortEdges, FixedEdgesAndLongEdgesStay) {
  TriMesh2 m = crowded_hexagon({0.15, 0.08});
  std::vector<bool> all_fixed(8, true);
  const TriMesh2 before = m;
  auto r = collapse_short_edges(m, all_fixed, UniformSizeField2(1.0), 40.0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->collapsed, 0);
  EXPECT_EQ(m.points, before.points);
  // A coarse target: no edge is short, nothing moves.
  std::vector<bool> fixed = {true, true, true, true, true, true, false, false};
  r = collapse_short_edges(m, fixed, UniformSizeField2(0.1), 40.0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->collapsed, 0);
  EXPECT_EQ(m.triangles, before.triangles);
}

TEST(CollapseShortEdges, AnEdgeOnTheMeshBorderStays) {
  // Edges 0-2 and 1-2 are short but have one triangle each: a collapse
  // there would change the domain.
  TriMesh2 thin;
  thin.points = {{0, 0}, {1, 0}, {0.5, 0.05}, {0.5, -1}};
  thin.triangles = {{0, 1, 2}, {0, 3, 1}};
  std::vector<bool> fixed = {true, true, false, true};
  auto r = collapse_short_edges(thin, fixed, UniformSizeField2(1.0), 40.0);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->collapsed, 0);
  EXPECT_EQ(thin.points.size(), 4u);
  expect_valid(thin);
}

TEST(CollapseShortEdges, BadArgumentsAreRejected) {
  TriMesh2 m = crowded_hexagon({0.15, 0.08});
  std::vector<bool> short_flags(3, false);
  EXPECT_EQ(collapse_short_edges(m, short_flags, UniformSizeField2(1.0), 40.0).status().code(),
            absl::StatusCode::kInvalidArgument);
  std::vector<bool> fixed(8, false);
  EXPECT_EQ(collapse_short_edges(m, fixed, UniformSizeField2(0.0), 40.0).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(collapse_short_edges(m, fixed, UniformSizeField2(NAN), 40.0).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral
