// File: refine_shapes_test.cpp
// Circumcentre insertion for badly shaped triangles that are small enough to
// pass the size test: better angles, boundary untouched, input corners kept.
#include "core/front/refine_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/front/constrained_delaunay.h"
#include "core/front/frontal_insertion.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

double worst_angle(const Triangulation& tri) {
  double w = 180;
  for (int t = 0; t < tri.num_slots(); ++t) {
    if (!tri.alive(t)) continue;
    w = std::min(w, testing::min_angle_deg(tri.point(tri.vertex(t, 0)), tri.point(tri.vertex(t, 1)),
                                           tri.point(tri.vertex(t, 2))));
  }
  return w;
}

TEST(RefineShapes, FixesTheTriangleNextToASharpCorner) {
  // A 30 degree wedge: across the corner the frontal pass leaves a triangle
  // of three boundary nodes with a ~24 degree angle.
  UniformSizeField2 h(2.0);
  const PlanarDomain d = testing::wedge(100, 30, h);
  Triangulation tri;
  ASSERT_TRUE(build_constrained_delaunay(d, &tri).ok());
  std::vector<double> vsize(tri.num_vertices(), 2.0);
  ASSERT_TRUE(refine_frontal(&tri, &vsize, h, FrontalOptions{}, nullptr).ok());
  const double before = worst_angle(tri);
  ASSERT_LT(before, 29.0);
  const int n_before = tri.num_vertices();
  ASSERT_TRUE(refine_shapes(&tri, &vsize, h, ShapeOptions{}, nullptr).ok());
  EXPECT_GT(tri.num_vertices(), n_before);
  EXPECT_GE(worst_angle(tri), 29.99);  // only the input corner is left
  for (const auto& loop : d.loops) {
    for (std::size_t k = 0; k < loop.size(); ++k) {
      int t, i;
      ASSERT_TRUE(tri.find_edge(loop[k], loop[(k + 1) % loop.size()], &t, &i));
      EXPECT_TRUE(tri.constrained(t, i));
    }
  }
}

TEST(RefineShapes, LeavesInputCornersAlone) {
  // A bare 20 degree triangle: its small angle is the input's own.
  PlanarDomain d;
  d.points = {{0, 0}, {10, 0}, {10 * std::cos(0.349), 10 * std::sin(0.349)}};
  d.loops = {{0, 1, 2}};
  Triangulation tri;
  ASSERT_TRUE(build_constrained_delaunay(d, &tri).ok());
  UniformSizeField2 h(20.0);
  std::vector<double> vsize(tri.num_vertices(), 20.0);
  ASSERT_TRUE(refine_shapes(&tri, &vsize, h, ShapeOptions{}, nullptr).ok());
  EXPECT_EQ(tri.num_vertices(), 3 + 4);
}

TEST(RefineShapes, VertexBoundIsResourceExhausted) {
  UniformSizeField2 h(2.0);
  const PlanarDomain d = testing::wedge(100, 30, h);
  Triangulation tri;
  ASSERT_TRUE(build_constrained_delaunay(d, &tri).ok());
  std::vector<double> vsize(tri.num_vertices(), 2.0);
  ASSERT_TRUE(refine_frontal(&tri, &vsize, h, FrontalOptions{}, nullptr).ok());
  ShapeOptions opt;
  opt.max_vertices = static_cast<std::size_t>(tri.num_vertices());
  EXPECT_EQ(refine_shapes(&tri, &vsize, h, opt, nullptr).code(), absl::StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace bicameral
