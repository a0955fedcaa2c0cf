// The polar rings pattern (polar_patterns.cpp) for graded quad chambers:
// six kites about the source, then kPolarQuadSectors (12) cells per ring,
// each cell two partner triangles of one layer forming a convex quad; ring
// nodes on the layer radii at evenly spaced angles from `direction`, the
// kite tips 1.1 x r_1 out (kite_tip_radius of a 60-degree kite); the rings
// tile the outer dodecagon.
// And the refusals: open rays, an odd sector count, no front, too many
// triangles.
#include <gtest/gtest.h>

#include "core/chamber/template_patterns.h"
#include "tests/core/chamber/template_checks.h"
#include "tests/core/chamber/unit_faces.h"

namespace bicameral {
namespace {

using testing::all_counter_clockwise;
using testing::area;
using testing::corners;
using testing::interior_chamber;

TEST(PolarPatterns, KitesThenRingsOfPairedCellsOnTheLayerRadii) {
  LocalChamber c = interior_chamber({1, 2}, 1, 6);
  const double theta0 = 0.3;
  c.direction = Vec2(std::cos(theta0), std::sin(theta0));
  const std::vector<double> radii{1, 2, 3.5, 6};
  const ChamberRays rays(c, kPolarQuadSectors, radii);
  auto t = polar_rings_pattern(rays, 4);
  ASSERT_TRUE(t.ok()) << t.status();
  EXPECT_TRUE(t->lattice);
  EXPECT_EQ(t->layers, 4);
  EXPECT_EQ(t->center, 0);
  EXPECT_TRUE(all_counter_clockwise(*t));
  ASSERT_EQ(t->nodes.size(), 1u + 12 * 4);
  ASSERT_EQ(t->triangles.size(), 12u + 24 * 3);
  EXPECT_EQ(testing::triangles_at_center(*t), 12);
  // Node j of ring k at angle theta0 + 2 pi j / 12 and radius r_k; the odd
  // nodes of ring 1 (the kite tips) 1.1 r_1 out.
  for (int k = 1; k <= 4; ++k)
    for (int j = 0; j < 12; ++j) {
      const Vec2 d = t->nodes[1 + 12 * (k - 1) + j].point - c.source;
      const double expected = k == 1 && j % 2 ? 1.1 * radii[0] : radii[k - 1];
      EXPECT_NEAR(d.norm(), expected, 1e-9) << k << " " << j;
      EXPECT_NEAR(std::remainder(std::atan2(d.y(), d.x()) - theta0 - 2 * M_PI * j / 12, 2 * M_PI), 0, 1e-9);
    }
  // Partners: each other's, one layer, two shared nodes, a convex quad.
  for (std::size_t i = 0; i < t->triangles.size(); ++i) {
    const TemplateTriangle& a = t->triangles[i];
    ASSERT_GE(a.partner, 0);
    const TemplateTriangle& b = t->triangles[a.partner];
    EXPECT_EQ(b.partner, static_cast<int>(i));
    EXPECT_EQ(b.layer, a.layer);
    int shared = 0, lone = -1;
    for (int n : b.nodes) {
      const bool in_a = std::count(a.nodes.begin(), a.nodes.end(), n) > 0;
      shared += in_a;
      if (!in_a) lone = n;
    }
    ASSERT_EQ(shared, 2);
    // The quad: a's corners with b's own node inserted after a's first shared one.
    std::vector<Vec2> quad;
    for (int k = 0; k < 3; ++k) {
      quad.push_back(t->nodes[a.nodes[k]].point);
      const int next = a.nodes[(k + 1) % 3];
      if (std::count(b.nodes.begin(), b.nodes.end(), a.nodes[k]) && std::count(b.nodes.begin(), b.nodes.end(), next))
        quad.push_back(t->nodes[lone].point);
    }
    ASSERT_EQ(quad.size(), 4u);
    for (int k = 0; k < 4; ++k) {
      const Vec2 u = quad[(k + 1) % 4] - quad[k], v = quad[(k + 2) % 4] - quad[(k + 1) % 4];
      EXPECT_GT(u.x() * v.y() - u.y() * v.x(), 0) << "cell of triangle " << i << " is not convex";
    }
  }
  // The rings tile the dodecagon of the outer radius.
  double total = 0;
  for (const TemplateTriangle& tr : t->triangles) total += area(corners(*t, tr));
  EXPECT_NEAR(total, 0.5 * 12 * 36 * std::sin(M_PI / 6), 1e-9);
}

TEST(PolarPatterns, OddSectorsAndNoFrontAreRefused) {
  const LocalChamber c = interior_chamber({0, 0}, 1, 3);
  const std::string why = "polar rings need an even sector count and a front";
  auto t = polar_rings_pattern(ChamberRays(c, 7, {1, 2}), 2);
  EXPECT_EQ(t.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(t.status().message(), why);
  t = polar_rings_pattern(ChamberRays(c, 8, {1, 2}), 0);
  EXPECT_EQ(t.status().message(), why);
  std::vector<Vec2> points{Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)};
  LocalChamber corner;
  corner.kind = SourceKind::kFaceVertex;
  corner.source_point = 0, corner.side_b = {1}, corner.side_a = {2};
  corner.size = 1, corner.radius = 1;
  // About a boundary source the rings are a sector between its sides: an odd
  // sector count is refused there too, an even one is laid.
  t = polar_rings_pattern(ChamberRays(corner, points, 3), 1);
  EXPECT_EQ(t.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(t.status().message(), why);
  t = polar_rings_pattern(ChamberRays(corner, points, 2), 1);
  EXPECT_TRUE(t.ok()) << t.status();
  t = polar_rings_pattern(ChamberRays(c, 8, {1, 2}), 500001);  // 16 x 500001 > 8e6
  EXPECT_EQ(t.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(t.status().message(), "a polar chamber template would have too many triangles");
}

}  // namespace
}  // namespace bicameral
