// The corner plan of square-grid chambers (quad_corner.h) and the side
// spacing the boundary stage gives a corner for it: b·s_l inside R where the
// grid is mapped in polar coordinates (60°, 120°), s_l elsewhere and for
// equilateral triangles.
#include "core/boundary/quad_corner.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/boundary/build_virtual_geometry.h"
#include "core/boundary/discretize_boundary.h"
#include "core/boundary/edge_polylines.h"

namespace bicameral {
namespace {

double deg(double d) { return d * M_PI / 180; }

TEST(QuadCorner, PlansTheAffineGridWhereItsRhombiAreSquareEnough) {
  for (auto [alpha, sectors] : std::vector<std::pair<double, int>>{{90, 1}, {100, 1}, {135, 2}, {180, 2}, {270, 3}}) {
    const QuadCornerPlan p = plan_quad_corner(deg(alpha));
    EXPECT_FALSE(p.polar) << alpha;
    EXPECT_EQ(p.sectors, sectors) << alpha;
    EXPECT_EQ(p.side_factor, 1.0) << alpha;
    EXPECT_GE(std::sin(deg(alpha) / p.sectors), 0.9) << alpha;
  }
}

TEST(QuadCorner, PlansThePolarMapNearSixtyAndOneHundredTwentyDegrees) {
  const QuadCornerPlan p60 = plan_quad_corner(deg(60));
  EXPECT_TRUE(p60.polar);
  EXPECT_EQ(p60.sectors, 1);
  EXPECT_NEAR(p60.side_factor, std::sqrt(1.5), 1e-12);  // radial b, across b·2/3: both sqrt(1.5)^±1
  const QuadCornerPlan p120 = plan_quad_corner(deg(120));
  EXPECT_TRUE(p120.polar);
  EXPECT_EQ(p120.sectors, 1);
  EXPECT_NEAR(p120.side_factor, std::sqrt(0.75), 1e-12);
  // Sharper than 57.6°, no polar cell keeps its sides in [0.8, 1.25] s_l.
  const QuadCornerPlan p45 = plan_quad_corner(deg(45));
  EXPECT_FALSE(p45.polar);
  EXPECT_EQ(p45.side_factor, 1.0);
}

// One triangle with corners of 60° at the origin.
struct Triangle60 {
  Surface surface;
  Topology topology;
  std::vector<Polyline3> lines;
  Triangle60() {
    surface.nodes = {Vec3(0, 0, 0), Vec3(40, 0, 0), Vec3(20, 20 * std::sqrt(3.0), 0)};
    surface.triangles = {{0, 1, 2}};
    topology = *build_topology(surface, {});
    lines = *edge_polylines(surface, topology);
  }
};

// Spacing of the nodes within R of the corner on the edge from it along x.
std::vector<double> corner_spacing(const Triangle60& t, const SizingRequest& sizing) {
  auto vg = build_virtual_geometry(t.surface, t.topology, t.lines, sizing);
  EXPECT_TRUE(vg.ok()) << vg.status();
  if (!vg.ok()) return {};
  auto d = discretize_boundary(t.surface, t.topology, t.lines, vg->profiles, {});
  EXPECT_TRUE(d.ok()) << d.status();
  if (!d.ok()) return {};
  for (const EdgeDiscretization& e : d->edges) {
    if (!(e.points.front().norm() < 1e-9 && std::abs(e.points[1].y()) < 1e-9)) continue;
    std::vector<double> out;
    for (std::size_t i = 1; i < e.points.size() && e.points[i].x() <= sizing.local_controls[0].radius + 1e-9; ++i)
      out.push_back(e.points[i].x() - e.points[i - 1].x());
    return out;
  }
  ADD_FAILURE() << "no edge starts at the corner along x";
  return {};
}

TEST(QuadCorner, SidesOfASixtyDegreeQuadCornerAreSpacedForThePolarGrid) {
  const Triangle60 t;
  SizingRequest sizing;
  sizing.global_size = 8;
  LocalControl c;
  c.kind = SourceKind::kFaceVertex;
  c.location = Vec3::Zero();
  c.local_size = 0.5;
  c.radius = 5;
  sizing.local_controls = {c};
  // Triangles: s_l.
  for (double s : corner_spacing(t, sizing)) EXPECT_NEAR(s, 0.5, 1e-9);
  // Quads: sqrt(1.5) s_l asked, 5 / 0.612 = 8.2 segments rounded to an even 8.
  sizing.element_type = ElementType::kQuad;
  auto vg = build_virtual_geometry(t.surface, t.topology, t.lines, sizing);
  ASSERT_TRUE(vg.ok()) << vg.status();
  EXPECT_NEAR(vg->side_factors[0], std::sqrt(1.5), 1e-9);
  const std::vector<double> quad = corner_spacing(t, sizing);
  EXPECT_EQ(quad.size(), 8u);
  for (double s : quad) EXPECT_NEAR(s, 0.625, 1e-9);
  // Right triangles in a triangle request lay the same grid.
  sizing.element_type = ElementType::kTriangle;
  sizing.local_controls[0].triangle_shape = TriangleShape::kRight;
  EXPECT_EQ(corner_spacing(t, sizing).size(), 8u);
}

}  // namespace
}  // namespace bicameral
