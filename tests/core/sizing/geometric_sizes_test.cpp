// File: geometric_sizes_test.cpp
// The geometric sizes against closed forms: a cylinder and a sphere get
// 2 r sin(pi / N) at every node, a hole's edge its circle's, a flat plate
// nothing, a thin strip its width; the field grows at ln(beta) away from a
// source; min_size floors it; bad options are refused.
#include "core/sizing/geometric_sizes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/io/read_surface.h"
#include "core/topology/topology.h"
#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

GeometricSizes sizes_of(const Surface& s, double sg, int segments = 16, double min_size = 0) {
  auto topo = build_topology(s, TopologyOptions{});
  EXPECT_TRUE(topo.ok()) << topo.status();
  GeometricSizeOptions o;
  o.global_size = sg;
  o.curvature_segments = segments;
  o.min_size = min_size;
  auto g = geometric_sizes(s, *topo, o);
  EXPECT_TRUE(g.ok()) << g.status();
  return *g;
}

std::pair<double, double> range(const std::vector<double>& v) {
  return {*std::min_element(v.begin(), v.end()), *std::max_element(v.begin(), v.end())};
}

TEST(GeometricSizes, ACylinderGetsItsCurvatureSizeAtEveryNode) {
  const double r = 10;
  const Surface s = test::cylinder(r, 20, 1.0);
  const GeometricSizes g = sizes_of(s, 100);
  ASSERT_TRUE(g.active);
  const double exact = 2 * r * std::sin(M_PI / 16);
  const auto [lo, hi] = range(g.node_size);
  EXPECT_GT(lo, 0.8 * exact);
  EXPECT_LT(hi, 1.1 * exact);
}

TEST(GeometricSizes, ASphereZoneGetsItsCurvatureSize) {
  const double r = 12;
  const Surface s = test::sphere_zone(r, 1.2, 1.0);
  const GeometricSizes g = sizes_of(s, 100, 24);
  const double exact = 2 * r * std::sin(M_PI / 24);
  const auto [lo, hi] = range(g.node_size);
  EXPECT_GT(lo, 0.75 * exact);
  EXPECT_LT(hi, 1.1 * exact);
}

TEST(GeometricSizes, AFlatPlateAsksForNothingAndZeroSegmentsTurnCurvatureOff) {
  const GeometricSizes flat = sizes_of(test::square(100), 4);
  EXPECT_FALSE(flat.active);
  // A cylinder of diameter 20 and height 20 at s_g 15: no curvature sizing,
  // and no width under s_g either.
  const GeometricSizes off = sizes_of(test::cylinder(10, 20, 1.0), 15, 0);
  EXPECT_FALSE(off.active);
  // Its width across, at s_g 100: proximity alone.
  const GeometricSizes across = sizes_of(test::cylinder(10, 20, 1.0), 100, 0);
  EXPECT_NEAR(range(across.node_size).first, 20, 0.5);
}

TEST(GeometricSizes, AHolesEdgeGetsItsCircleAndTheSizeGrowsAtLnBetaAway) {
  // A disc of radius 20 with a hole of radius 3: the hole's nodes at the
  // circle's size, every node ln(beta) times its distance along the mesh
  // from the hole above it (between 1 and 1.2 times the straight distance).
  const Surface s = test::planar_annulus(3, 20, 0.6);
  const double sg = 5;
  const GeometricSizes g = sizes_of(s, sg);
  const double hole = 2 * 3 * std::sin(M_PI / 16);
  double at_hole = 0;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    const double r = std::hypot(s.nodes[i].x(), s.nodes[i].y());
    if (std::abs(r - 3) < 1e-6) at_hole = std::max(at_hole, g.node_size[i]);
    const double straight = hole + std::log(1.4) * (r - 3);
    EXPECT_GE(g.node_size[i], std::min(sg, straight) - 1e-9) << i;
    EXPECT_LE(g.node_size[i], std::min(sg, hole + 1.2 * std::log(1.4) * (r - 3)) + 1e-9) << i;
  }
  EXPECT_NEAR(at_hole, hole, 0.01 * hole);
}

TEST(GeometricSizes, AThinStripGetsItsWidth) {
  // A 30 x 0.3 strip as one face: every boundary node across from the other
  // long side at 0.3.
  Surface s;
  const int n = 100;
  for (int i = 0; i <= n; ++i) s.nodes.push_back({30.0 * i / n, 0, 0}), s.nodes.push_back({30.0 * i / n, 0.3, 0});
  for (int i = 0; i < n; ++i) {
    s.triangles.push_back({2 * i, 2 * i + 2, 2 * i + 3});
    s.triangles.push_back({2 * i, 2 * i + 3, 2 * i + 1});
  }
  const GeometricSizes g = sizes_of(s, 4);
  for (int i = 5; i < n - 5; ++i) EXPECT_NEAR(g.node_size[2 * i], 0.3, 1e-9) << i;
  // The strip's ends are no narrower than the strip: a corner's next nodes
  // along the boundary are not across it.
  EXPECT_NEAR(*std::min_element(g.node_size.begin(), g.node_size.end()), 0.3, 1e-9);
}

// The corpus plate split by strips 0.3 and 0.8 wide (faces tagged, nodes
// every 2 along the strips): every node along a strip's long sides gets the
// strip's width, its end corners too. Before, the inward direction at a node
// summed onto an uninitialized Eigen vector, and at s_g 4 one node of 32 got
// it (5.8 degree triangles in the strip); then the corners, which see the far
// side only around the corner, kept 0.97 (20 degree triangles at the strips'
// ends) until the segments beside them were measured from their midpoints.
TEST(GeometricSizes, TheCorpusStripsGetTheirWidthAlongTheirWholeLength) {
  auto s = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/narrow_faces.msh");
  ASSERT_TRUE(s.ok()) << s.status();
  const GeometricSizes g = sizes_of(*s, 4, 0);
  int checked = 0;
  for (std::size_t n = 0; n < s->nodes.size(); ++n) {
    const Vec3& p = s->nodes[n];
    for (const auto& [x, width] : {std::pair{40.0, 0.3}, {40.3, 0.3}, {70.3, 0.8}, {71.1, 0.8}})
      if (std::abs(p.x() - x) < 1e-9) {
        EXPECT_LE(g.node_size[n], width + 1e-9) << "node at " << p.x() << ", " << p.y();
        ++checked;
      }
  }
  EXPECT_EQ(checked, 4 * 16);
}

// The corpus wedge: one corner of 12 degrees at the origin, two of 84, and
// a hole. Only the tip is sharp; its sides grade at the width across the
// wedge, 2 sin(6 degrees) = 0.209 per unit (under ln 1.4 = 0.336).
TEST(GeometricSizes, TheWedgesTipIsItsOnlySharpCorner) {
  auto s = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/cad/acute_wedge.msh");
  ASSERT_TRUE(s.ok()) << s.status();
  const GeometricSizes g = sizes_of(*s, 4, 0);
  ASSERT_EQ(g.corners.size(), 1u);
  const SharpCorner& c = g.corners[0];
  EXPECT_LT(s->nodes[c.node].norm(), 1e-9);
  EXPECT_NEAR(c.angle * 180 / M_PI, 12.0, 1e-6);
  EXPECT_NEAR(c.slope, 2 * std::sin(6 * M_PI / 180), 1e-9);
  EXPECT_DOUBLE_EQ(c.tip_size, g.node_size[c.node]);
  EXPECT_TRUE(g.active);
  EXPECT_DOUBLE_EQ(c.size_at(0.5 * c.tip_size), c.tip_size);
  EXPECT_DOUBLE_EQ(c.size_at(10), 10 * c.slope);
  // A 25-degree corner grades at the H-shock bound, not across (0.433).
  Surface fan;
  fan.nodes = {Vec3(0, 0, 0), Vec3(50, 0, 0), Vec3(50 * std::cos(25 * M_PI / 180), 50 * std::sin(25 * M_PI / 180), 0)};
  fan.triangles = {{0, 1, 2}};
  const GeometricSizes f = sizes_of(fan, 4, 0);
  ASSERT_EQ(f.corners.size(), 1u);
  EXPECT_NEAR(f.corners[0].slope, std::log(1.4), 1e-12);
  // Squares have no sharp corner.
  EXPECT_TRUE(sizes_of(test::square(100), 4).corners.empty());
}

TEST(GeometricSizes, MinSizeFloorsTheSizes) {
  const GeometricSizes g = sizes_of(test::cylinder(2, 10, 0.2), 10, 16, 1.0);
  EXPECT_NEAR(range(g.node_size).first, 1.0, 1e-12);
}

TEST(GeometricSizes, BadOptionsAreRefused) {
  const Surface s = test::square(10);
  auto topo = build_topology(s, TopologyOptions{});
  ASSERT_TRUE(topo.ok());
  GeometricSizeOptions o;
  o.global_size = 1;
  o.curvature_segments = 2;
  EXPECT_EQ(geometric_sizes(s, *topo, o).status().code(), absl::StatusCode::kInvalidArgument);
  o.curvature_segments = 16;
  o.min_size = 2;
  EXPECT_EQ(geometric_sizes(s, *topo, o).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral
