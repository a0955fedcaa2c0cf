// File: constrained_delaunay_test.cpp
// The boundary CDT: every loop node a vertex, every segment an edge (no
// Steiner point), only interior triangles, constrained Delaunay elsewhere.
#include "core/front/constrained_delaunay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/front/validate_planar_domain.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

using testing::domain_area;

double triangulated_area(const Triangulation& tri) {
  double a = 0;
  for (int t = 0; t < tri.num_slots(); ++t)
    if (tri.alive(t)) a += 0.5 * signed_area2(tri.point(tri.vertex(t, 0)), tri.point(tri.vertex(t, 1)), tri.point(tri.vertex(t, 2)));
  return a;
}

void expect_valid_cdt(const PlanarDomain& d, const Triangulation& tri) {
  ASSERT_TRUE(validate_planar_domain(d).ok());
  // Vertices: the domain's points, then 4 unused box corners; no Steiner point.
  EXPECT_EQ(tri.num_vertices(), static_cast<int>(d.points.size()) + 4);
  for (std::size_t i = 0; i < d.points.size(); ++i) EXPECT_EQ(tri.point(static_cast<int>(i)), d.points[i]);
  for (int c = 0; c < 4; ++c) EXPECT_LT(tri.vertex_triangle(static_cast<int>(d.points.size()) + c), 0);
  EXPECT_NEAR(triangulated_area(tri), domain_area(d), 1e-9 * domain_area(d));
  for (const auto& loop : d.loops) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      int t, i;
      ASSERT_TRUE(tri.find_edge(loop[k], loop[(k + 1) % loop.size()], &t, &i));
      EXPECT_TRUE(tri.constrained(t, i));
      EXPECT_LT(tri.neighbor(t, i), 0);  // the outside is gone
    }
  }
  for (int t = 0; t < tri.num_slots(); ++t) {
    if (!tri.alive(t)) continue;
    const auto& tr = tri.tri(t);
    EXPECT_EQ(orient2d(tri.point(tr.v[0]), tri.point(tr.v[1]), tri.point(tr.v[2])), Orientation::kPositive);
    for (int i = 0; i < 3; ++i) {
      const int u = tr.n[i];
      if (u < 0 || tri.constrained(t, i)) continue;
      const int w = tri.vertex(u, tri.edge_to(u, t));
      EXPECT_NE(incircle(tri.point(tr.v[0]), tri.point(tr.v[1]), tri.point(tr.v[2]), tri.point(w)), Orientation::kPositive);
    }
  }
}

TEST(BuildConstrainedDelaunay, SquareWithHole) {
  UniformSizeField2 h(5.0);
  const PlanarDomain d = testing::square_with_hole(100, 20, h);
  Triangulation tri;
  ASSERT_TRUE(build_constrained_delaunay(d, &tri).ok());
  expect_valid_cdt(d, tri);
}

// A comb: long thin teeth whose segments the unconstrained Delaunay
// triangulation does not contain, so they must be recovered by flips.
TEST(BuildConstrainedDelaunay, CombNeedsSegmentRecovery) {
  PlanarDomain d;
  const int teeth = 12;
  const double w = 2.0 * teeth - 1;  // tooth k spans x in [2k, 2k + 1]
  d.points = {{0, 0}, {w, 0}, {w, 10}};
  for (int k = teeth - 1; k >= 1; --k) {
    d.points.push_back({2.0 * k, 10});
    d.points.push_back({2.0 * k, 0.2});  // down the slot left of tooth k
    d.points.push_back({2.0 * k - 1, 0.2});
    d.points.push_back({2.0 * k - 1, 10});
  }
  d.points.push_back({0, 10});
  std::vector<int> loop;
  for (std::size_t i = 0; i < d.points.size(); ++i) loop.push_back(static_cast<int>(i));
  d.loops.push_back(loop);
  ASSERT_TRUE(validate_planar_domain(d).ok()) << validate_planar_domain(d).message();
  Triangulation tri;
  ASSERT_TRUE(build_constrained_delaunay(d, &tri).ok());
  expect_valid_cdt(d, tri);
}

TEST(BuildConstrainedDelaunay, InteriorPointBecomesAVertex) {
  UniformSizeField2 h(10.0);
  PlanarDomain d = testing::square_domain(100, h);
  d.points.push_back({31, 47});
  Triangulation tri;
  ASSERT_TRUE(build_constrained_delaunay(d, &tri).ok());
  EXPECT_GE(tri.vertex_triangle(static_cast<int>(d.points.size()) - 1), 0);
  expect_valid_cdt(d, tri);
}

TEST(BuildConstrainedDelaunay, InteriorPointOutsideIsInvalidArgument) {
  UniformSizeField2 h(10.0);
  PlanarDomain d = testing::square_domain(100, h);
  d.points.push_back({131, 47});
  Triangulation tri;
  const absl::Status st = build_constrained_delaunay(d, &tri);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("outside"), std::string::npos) << st.message();
}

TEST(BuildConstrainedDelaunay, InteriorPointOnASegmentIsInvalidArgument) {
  UniformSizeField2 h(10.0);
  PlanarDomain d = testing::square_domain(100, h);
  d.points.push_back({100, 45});  // on the right side, between two nodes
  Triangulation tri;
  const absl::Status st = build_constrained_delaunay(d, &tri);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("lies on loop 0 segment"), std::string::npos) << st.message();
}

TEST(BuildConstrainedDelaunay, HoleOutsideTheOuterLoopIsInvalidArgument) {
  UniformSizeField2 h(10.0);
  PlanarDomain d = testing::square_domain(100, h);
  testing::add_circle_loop(&d, {200, 50}, 10, 12, true);
  ASSERT_TRUE(validate_planar_domain(d).ok());
  Triangulation tri;
  const absl::Status st = build_constrained_delaunay(d, &tri);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("loop 1"), std::string::npos) << st.message();
}

TEST(BuildConstrainedDelaunay, HoleInsideAHoleIsInvalidArgument) {
  UniformSizeField2 h(10.0);
  PlanarDomain d = testing::square_domain(100, h);
  testing::add_circle_loop(&d, {50, 50}, 30, 24, true);
  testing::add_circle_loop(&d, {50, 50}, 10, 12, true);
  ASSERT_TRUE(validate_planar_domain(d).ok());
  Triangulation tri;
  const absl::Status st = build_constrained_delaunay(d, &tri);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("loop 2"), std::string::npos) << st.message();
}

}  // namespace
}  // namespace bicameral
