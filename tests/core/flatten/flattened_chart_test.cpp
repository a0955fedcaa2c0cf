// FlattenedChart through the FaceChart interface: to_2d and to_3d invert
// each other, every mapped point lies on the input surface, boundary nodes
// land on the chart's boundary, normals point outward, the stretch is the
// map's length scale.
#include "core/flatten/flattened_chart.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

#include "core/flatten/face_chart.h"
#include "core/flatten/triangle_grid3.h"
#include "core/geom/predicates.h"
#include "core/io/read_surface.h"
#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

double diagonal(const Surface& s) {
  Eigen::AlignedBox3d box;
  for (const Vec3& p : s.nodes) box.extend(p);
  return box.diagonal().norm();
}

std::vector<Surface> surfaces() {
  auto plate = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/curved_plate.msh");
  EXPECT_TRUE(plate.ok());
  return {*plate, test::sphere_zone(10, M_PI / 3, 0.7), test::cylinder(5, 6, 0.5)};
}

TEST(FlattenedChart, ChartFaceBuildsOneForCurvedFaces) {
  for (const Surface& s : surfaces()) {
    auto chart = chart_face(s, test::whole_face(s));
    ASSERT_TRUE(chart.ok()) << chart.status();
    EXPECT_NE(dynamic_cast<const FlattenedChart*>(chart->get()), nullptr);
  }
}

TEST(FlattenedChart, MapsRoundTripAndStayOnTheSurface) {
  for (const Surface& s : surfaces()) {
    auto chart = chart_face(s, test::whole_face(s));
    ASSERT_TRUE(chart.ok()) << chart.status();
    const double d = diagonal(s);
    const TriangleGrid3 input(s.nodes, s.triangles);
    for (std::size_t n = 0; n < s.nodes.size(); n += 3)
      EXPECT_LE(((*chart)->to_3d((*chart)->to_2d(s.nodes[n])) - s.nodes[n]).norm(), 1e-9 * d);
    // Points inside input triangles, in 3D and back.
    for (std::size_t t = 0; t < s.triangles.size(); t += 5) {
      const auto& tri = s.triangles[t];
      const Vec3 p = 0.5 * s.nodes[tri[0]] + 0.3 * s.nodes[tri[1]] + 0.2 * s.nodes[tri[2]];
      const Vec3 back = (*chart)->to_3d((*chart)->to_2d(p));
      EXPECT_LE((back - p).norm(), 1e-9 * d);
      EXPECT_LE(input.nearest(back).distance, 1e-6 * d);
    }
  }
}

// to_surface: the smooth surface the facets sample. On a sphere zone of
// radius 10 tessellated at 2.5 (facets up to about 0.15 inside the sphere)
// and a cylinder of radius 5 at 1.5, points of the input triangles land
// within a tenth of the facets' distance of the true surface (a sixteenth
// on the sphere, sixty times closer on the cylinder), and
// within a third at the face's rim, whose node normals see one side only;
// at input nodes the point is the node.
TEST(FlattenedChart, SurfacePointsLieOnTheSurfaceTheFacetsSample) {
  struct Case {
    Surface surface;
    std::function<double(const Vec3&)> off;  // distance to the true surface
  };
  const Case cases[] = {{test::sphere_zone(10, M_PI / 3, 2.5), [](const Vec3& p) { return std::abs(p.norm() - 10); }},
                        {test::cylinder(5, 6, 1.5), [](const Vec3& p) { return std::abs(std::hypot(p.x(), p.y()) - 5); }}};
  for (const Case& c : cases) {
    const Surface& s = c.surface;
    auto chart = chart_face(s, test::whole_face(s));
    ASSERT_TRUE(chart.ok()) << chart.status();
    std::map<std::pair<int, int>, int> uses;
    for (const auto& t : s.triangles)
      for (int k = 0; k < 3; ++k) ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
    std::vector<char> rim(s.nodes.size(), 0);
    for (const auto& [e, n] : uses)
      if (n == 1) rim[e.first] = rim[e.second] = 1;
    double facets = 0, smooth_inside = 0, smooth_rim = 0;
    for (const auto& tri : s.triangles)
      for (const Vec3& w : {Vec3(1 / 3.0, 1 / 3.0, 1 / 3.0), Vec3(0.5, 0.5, 0), Vec3(0.6, 0.2, 0.2)}) {
        const Vec3 p = w[0] * s.nodes[tri[0]] + w[1] * s.nodes[tri[1]] + w[2] * s.nodes[tri[2]];
        const Vec2 q = (*chart)->to_2d(p);
        facets = std::max(facets, c.off((*chart)->to_3d(q)));
        double& smooth = rim[tri[0]] || rim[tri[1]] || rim[tri[2]] ? smooth_rim : smooth_inside;
        smooth = std::max(smooth, c.off((*chart)->to_surface(q)));
      }
    for (std::size_t n = 0; n < s.nodes.size(); n += 7)
      EXPECT_LE(((*chart)->to_surface((*chart)->to_2d(s.nodes[n])) - s.nodes[n]).norm(), 1e-9 * diagonal(s));
    std::printf("[ figures  ] off the true surface: facets %.4f, smooth %.5f inside, %.5f at the rim\n", facets,
                smooth_inside, smooth_rim);
    EXPECT_GT(facets, 0.05);
    EXPECT_LT(smooth_inside, facets / 10);
    EXPECT_LT(smooth_rim, facets / 3);
  }
}

TEST(FlattenedChart, PointsOutsideTheChartMapOntoTheSurfaceBoundary) {
  const Surface s = test::sphere_zone(10, M_PI / 3, 0.7);
  auto chart = chart_face(s, test::whole_face(s));
  ASSERT_TRUE(chart.ok());
  const TriangleGrid3 input(s.nodes, s.triangles);
  for (int i = 0; i < 16; ++i) {
    const Vec2 q = 50.0 * Vec2(std::cos(i * 0.4), std::sin(i * 0.4));
    const Vec3 p = (*chart)->to_3d(q);
    EXPECT_LE(input.nearest(p).distance, 1e-9 * diagonal(s));
    EXPECT_NEAR(p.z(), 10 * std::cos(M_PI / 3), 1e-9);  // on the rim of the cap
  }
}

TEST(FlattenedChart, BoundaryNodesLandOnTheChartBoundarySegment) {
  const Surface s = test::sphere_zone(10, M_PI / 3, 0.7);
  auto chart = chart_face(s, test::whole_face(s));
  ASSERT_TRUE(chart.ok());
  // The rim's first two nodes and points between them.
  const int rim = static_cast<int>(s.nodes.size()) - test::ring_count(2 * M_PI * 10 * std::sin(M_PI / 3), 0.7);
  const Vec3 &a = s.nodes[rim], &b = s.nodes[rim + 1];
  const Vec2 qa = (*chart)->to_2d(a), qb = (*chart)->to_2d(b);
  for (double t : {0.1, 0.5, 0.9}) {
    const Vec2 q = (*chart)->to_2d((1 - t) * a + t * b);
    EXPECT_NEAR((q - ((1 - t) * qa + t * qb)).norm(), 0.0, 1e-12 * (qb - qa).norm());
  }
}

TEST(FlattenedChart, NormalsPointOutward) {
  const Surface s = test::cylinder(5, 6, 0.5);
  auto chart = chart_face(s, test::whole_face(s));
  ASSERT_TRUE(chart.ok());
  for (std::size_t n = 0; n < s.nodes.size(); n += 11) {
    const Vec3& p = s.nodes[n];
    EXPECT_GT((*chart)->normal_at(p).dot(Vec3(p.x(), p.y(), 0).normalized()), 0.99);
  }
}

TEST(FlattenedChart, StretchIsTheLengthScaleOfTheMap) {
  const Surface s = test::sphere_zone(10, M_PI / 3, 0.5);
  auto chart = chart_face(s, test::whole_face(s));
  ASSERT_TRUE(chart.ok());
  // A short chart step from a node, mapped back: its 3D length over its 2D
  // length is the stretch there (the map is conformal: any direction).
  const std::size_t rim = test::ring_count(2 * M_PI * 10 * std::sin(M_PI / 3), 0.5);
  for (std::size_t n = 0; n + rim < s.nodes.size(); n += 37) {  // interior nodes: the step stays in the chart
    const Vec2 q = (*chart)->to_2d(s.nodes[n]);
    const double step = 1e-3;
    for (const Vec2& dir : {Vec2(1, 0), Vec2(0, 1), Vec2(0.6, -0.8)}) {
      const Vec3 p0 = (*chart)->to_3d(q - step * dir), p1 = (*chart)->to_3d(q + step * dir);
      const double ratio = (p1 - p0).norm() / (2 * step);
      EXPECT_NEAR(ratio / (*chart)->stretch_at(q), 1.0, 0.06) << n;
    }
  }
}

}  // namespace
}  // namespace bicameral
