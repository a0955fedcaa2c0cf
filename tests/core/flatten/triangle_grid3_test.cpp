// TriangleGrid3::nearest against a brute-force scan, for points on, near
// and far from the surface.
#include "core/flatten/triangle_grid3.h"

#include <gtest/gtest.h>

#include <limits>

#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

double brute_force_distance(const Surface& s, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& t : s.triangles)
    best = std::min(best, (closest_point_on_triangle(p, s.nodes[t[0]], s.nodes[t[1]], s.nodes[t[2]]).point - p).norm());
  return best;
}

TEST(TriangleGrid3, NearestMatchesBruteForce) {
  const Surface s = test::sphere_zone(10, M_PI / 2, 1.0);
  const TriangleGrid3 grid(s.nodes, s.triangles);
  unsigned state = 7u;
  auto next = [&] { state = state * 1664525u + 1013904223u; return (state >> 8) / double(1 << 24) - 0.5; };
  for (int i = 0; i < 300; ++i) {
    // Radii from inside the sphere to three times outside it.
    const Vec3 dir = Vec3(next(), next(), std::abs(next()) + 0.05).normalized();
    const Vec3 p = (10 + 30 * (next() + 0.5) * (i % 3 == 0 ? 1.0 : 0.01)) * dir;
    const TriangleGrid3::Hit hit = grid.nearest(p);
    ASSERT_GE(hit.triangle, 0);
    EXPECT_NEAR(hit.distance, brute_force_distance(s, p), 1e-12) << i;
    const auto& t = s.triangles[hit.triangle];
    const Vec3 back = hit.closest.barycentric[0] * s.nodes[t[0]] + hit.closest.barycentric[1] * s.nodes[t[1]] +
                      hit.closest.barycentric[2] * s.nodes[t[2]];
    EXPECT_NEAR((back - hit.closest.point).norm(), 0.0, 1e-12);
  }
}

// Points on the surface (the queries fidelity and quality make) are mostly
// answered from their own cell: the answer must still be the nearest.
TEST(TriangleGrid3, PointsOnTheSurfaceFindTheirTriangle) {
  const Surface s = test::sphere_zone(10, M_PI / 2, 0.7);
  const TriangleGrid3 grid(s.nodes, s.triangles);
  for (std::size_t t = 0; t < s.triangles.size(); t += 3) {
    const auto& tr = s.triangles[t];
    const Vec3 centroid = (s.nodes[tr[0]] + s.nodes[tr[1]] + s.nodes[tr[2]]) / 3;
    for (const Vec3& p : std::array<Vec3, 4>{centroid, s.nodes[tr[0]], Vec3(0.999 * centroid), Vec3(1.001 * s.nodes[tr[1]])}) {
      const TriangleGrid3::Hit hit = grid.nearest(p);
      ASSERT_GE(hit.triangle, 0);
      EXPECT_NEAR(hit.distance, brute_force_distance(s, p), 1e-12) << t;
    }
  }
}

// Far from the surface the search starts at the grid's edge, not at the
// query: a point a million radii away is answered like a near one.
TEST(TriangleGrid3, FarPointsAreAnsweredExactly) {
  const Surface s = test::sphere_zone(10, M_PI / 2, 0.5);
  const TriangleGrid3 grid(s.nodes, s.triangles);
  for (const Vec3& p : {Vec3(1e7, 3, -2), Vec3(-4e6, 2e6, 9e6), Vec3(0, 0, -1e8)})
    EXPECT_NEAR(grid.nearest(p).distance, brute_force_distance(s, p), 1e-9 * p.norm());
}

TEST(TriangleGrid3, PointOnAnEdgeHasAZeroCoordinate) {
  const Surface s = test::square(4);
  const TriangleGrid3 grid(s.nodes, s.triangles);
  const TriangleGrid3::Hit hit = grid.nearest(Vec3(1.5, 0, 0));  // on the boundary edge 0-1
  ASSERT_EQ(hit.triangle, 0);
  EXPECT_EQ(hit.closest.barycentric[2], 0.0);
  EXPECT_DOUBLE_EQ(hit.closest.barycentric[1], 1.5 / 4);
}

TEST(TriangleGrid3, EmptySetFindsNothing) {
  const TriangleGrid3 grid({}, {});
  EXPECT_EQ(grid.nearest(Vec3(1, 2, 3)).triangle, -1);
}

}  // namespace
}  // namespace bicameral
