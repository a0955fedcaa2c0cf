// build_chamber_template: the pattern picked for each kind of chamber and
// what it promises. An interior chamber is the hexagonal lattice of s_l (or
// R / N) laid past R; right triangles and quad faces a square grid, a quad
// face's cells paired; graded chambers rows on the layer radii, graded quad
// chambers polar rings. At a corner the boundary nodes are the template's
// own, unmoved, with the pattern past the sides forbidden; the sector
// lattice where it is near-equilateral, rows where no lattice fits. And the
// errors: no sides, a degenerate opening, too many layers or triangles.
#include "core/chamber/chamber_template.h"

#include <gtest/gtest.h>

#include <set>

#include "core/chamber/template_patterns.h"
#include "tests/core/chamber/template_checks.h"
#include "tests/core/chamber/unit_faces.h"

namespace bicameral {
namespace {

using testing::all_counter_clockwise;
using testing::angles_deg;
using testing::corners;
using testing::interior_chamber;
using testing::sides;
using testing::triangles_at_center;
using testing::triangles_in_layer;

ChamberTemplate build(const LocalChamber& c, const std::vector<Vec2>& points = {}) {
  auto t = build_chamber_template(c, points);
  EXPECT_TRUE(t.ok()) << t.status();
  return t.ok() ? *std::move(t) : ChamberTemplate{};
}

void expect_all_sides(const ChamberTemplate& t, double length) {
  for (const TemplateTriangle& tr : t.triangles)
    for (double s : sides(corners(t, tr))) ASSERT_NEAR(s, length, 1e-9 * length);
}

TEST(ChamberTemplate, AnInteriorChamberIsTheHexagonalLatticeOfItsSize) {
  LocalChamber c = interior_chamber({3, 4}, 0.5, 2);
  c.direction = Vec2(0, 1);
  const ChamberTemplate t = build(c);
  EXPECT_TRUE(t.lattice);
  ASSERT_GE(t.center, 0);
  EXPECT_EQ(t.nodes[t.center].point, c.source);
  EXPECT_EQ(t.nodes[t.center].domain_point, -1);
  EXPECT_TRUE(all_counter_clockwise(t));
  expect_all_sides(t, 0.5);  // every triangle equilateral, side s_l
  // Ring k holds 6 (2k - 1) triangles, the first six at the source.
  EXPECT_EQ(triangles_at_center(t), 6);
  for (int k = 1; k <= t.layers; ++k) EXPECT_EQ(triangles_in_layer(t, k), 6 * (2 * k - 1)) << k;
  EXPECT_EQ(static_cast<int>(t.triangles.size()), 6 * t.layers * t.layers);
  // Laid past R: the last ring's inner circle (k s cos 30°) is beyond R.
  EXPECT_GE(t.layers * 0.5 * std::cos(M_PI / 6), c.radius);
  // The lattice runs along `direction`: a node one size up from the source.
  bool along = false;
  for (const TemplateNode& n : t.nodes) along = along || (n.point - Vec2(3, 4.5)).norm() < 1e-12;
  EXPECT_TRUE(along);
}

TEST(ChamberTemplate, ALayerCountSpacesTheLatticeAtROverN) {
  LocalChamber c = interior_chamber({0, 0}, 0.5, 3);
  c.layer_count = 4;
  const ChamberTemplate t = build(c);
  EXPECT_TRUE(t.lattice);
  expect_all_sides(t, 0.75);
}

TEST(ChamberTemplate, RightTrianglesAreASquareGridAndQuadFacesPairTheCells) {
  LocalChamber c = interior_chamber({0, 0}, 1, 3);
  c.triangle_shape = TriangleShape::kRight;
  for (const bool cells : {false, true}) {
    SCOPED_TRACE(cells);
    c.quad_cells = cells;
    const ChamberTemplate t = build(c);
    EXPECT_TRUE(t.lattice);
    EXPECT_TRUE(all_counter_clockwise(t));
    EXPECT_EQ(triangles_at_center(t), 8);  // eight right triangles meet at S
    for (const TemplateTriangle& tr : t.triangles) {
      std::array<double, 3> a = angles_deg(corners(t, tr)), s = sides(corners(t, tr));
      std::sort(a.begin(), a.end()), std::sort(s.begin(), s.end());
      EXPECT_NEAR(a[0], 45, 1e-9);
      EXPECT_NEAR(a[2], 90, 1e-9);
      EXPECT_NEAR(s[0], 1, 1e-9);  // legs s_l
      if (!cells) {
        EXPECT_EQ(tr.partner, -1);
        continue;
      }
      // The partner is the other half of the square: same layer, across the diagonal.
      ASSERT_GE(tr.partner, 0);
      const TemplateTriangle& p = t.triangles[tr.partner];
      EXPECT_EQ(t.triangles[p.partner].nodes, tr.nodes);
      EXPECT_EQ(p.layer, tr.layer);
      int shared = 0;
      for (int u : tr.nodes) shared += std::count(p.nodes.begin(), p.nodes.end(), u);
      EXPECT_EQ(shared, 2);
    }
  }
}

TEST(ChamberTemplate, GradedInteriorChambersAreRowsOnTheLayerRadii) {
  // Ten ramp layers: most of them thin enough for one row each (a
  // Fibonacci chamber's thick layers are rows of rows, row_patterns_test).
  LocalChamber c = interior_chamber({1, 1}, 0.5, 6);
  c.layer_function = LayerFunction::kRamp;
  c.layer_count = 10;
  const ChamberTemplate t = build(c);
  auto layers = chamber_layers(layer_request(c));
  ASSERT_TRUE(layers.ok());
  ASSERT_FALSE(polar_rows_plan(*layers));
  EXPECT_FALSE(t.lattice);
  EXPECT_EQ(t.layers, static_cast<int>(layers->radii.size()));
  EXPECT_TRUE(all_counter_clockwise(t));
  // Every node but the source stands on a front, at a layer radius.
  for (std::size_t i = 0; i < t.nodes.size(); ++i) {
    if (static_cast<int>(i) == t.center) continue;
    const double r = (t.nodes[i].point - c.source).norm();
    double off = INFINITY;
    for (double radius : layers->radii) off = std::min(off, std::abs(r - radius));
    EXPECT_LT(off, 1e-9) << "node " << i << " at radius " << r;
  }
  EXPECT_EQ(triangles_at_center(t), 6);
}

TEST(ChamberTemplate, GradedQuadChambersAreLaidAsPolarRings) {
  LocalChamber c = interior_chamber({0, 0}, 1, 10);
  EXPECT_FALSE(laid_as_polar_rings(c));
  c.layer_function = LayerFunction::kFibonacci;
  c.layer_count = 6;
  EXPECT_FALSE(laid_as_polar_rings(c));  // graded, but equilateral: rows
  c.triangle_shape = TriangleShape::kRight;
  EXPECT_TRUE(laid_as_polar_rings(c));
  LocalChamber edge = c;
  edge.kind = SourceKind::kEdgePoint;
  EXPECT_TRUE(laid_as_polar_rings(edge));  // a sector of rings about a boundary source
  LocalChamber linear = interior_chamber({0, 0}, 1, 10);
  linear.triangle_shape = TriangleShape::kRight;
  linear.end_size = 3;  // a linear size function grades it too
  EXPECT_TRUE(laid_as_polar_rings(linear));
  const ChamberTemplate t = build(c);
  EXPECT_EQ(t.layers, 6);
  EXPECT_EQ(t.triangles.size(), 12u + 24u * 5);  // six kites, then 12 cells per ring
}

// A corner of opening `degrees` at the origin: node 0 the source, side_b
// along the x axis (nodes 1..n), side_a along the other side (n+1..2n),
// spaced `spacing`.
struct Corner {
  std::vector<Vec2> points;
  LocalChamber chamber;
};

Corner corner(double degrees, int n, double spacing, double radius) {
  Corner k;
  k.points.emplace_back(0, 0);
  const double a = degrees * M_PI / 180;
  for (int i = 1; i <= n; ++i) k.points.emplace_back(i * spacing, 0);
  for (int i = 1; i <= n; ++i) k.points.push_back(i * spacing * Vec2(std::cos(a), std::sin(a)));
  k.chamber.kind = SourceKind::kFaceVertex;
  k.chamber.source = {0, 0};
  k.chamber.source_point = 0;
  for (int i = 1; i <= n; ++i) k.chamber.side_b.push_back(i), k.chamber.side_a.push_back(n + i);
  k.chamber.size = spacing;
  k.chamber.radius = radius;
  return k;
}

// The boundary nodes are the template's own, unmoved; no other template
// node lies on a side's line inside the zone's reach, and every node past
// the sides' last nodes on those lines is forbidden.
void expect_pinned_to_the_sides(const ChamberTemplate& t, const Corner& k) {
  std::set<int> used;
  for (const TemplateNode& n : t.nodes) {
    if (n.domain_point < 0) continue;
    EXPECT_EQ(n.point, k.points[n.domain_point]);
    EXPECT_FALSE(n.forbidden);
    used.insert(n.domain_point);
  }
  EXPECT_TRUE(used.count(0)) << "the source is not the template's centre";
  EXPECT_EQ(t.nodes[t.center].domain_point, 0);
  for (int i : k.chamber.side_b) EXPECT_TRUE(used.count(i)) << "side node " << i << " unused";
  for (int i : k.chamber.side_a) EXPECT_TRUE(used.count(i)) << "side node " << i << " unused";
}

TEST(ChamberTemplate, ASixtyDegreeCornerIsOneSectorOfEquilateralLattice) {
  const Corner k = corner(60, 4, 1, 3);
  const ChamberTemplate t = build(k.chamber, k.points);
  EXPECT_FALSE(t.lattice);  // along a boundary the rows are relaxed afterwards
  EXPECT_TRUE(all_counter_clockwise(t));
  expect_pinned_to_the_sides(t, k);
  EXPECT_EQ(triangles_at_center(t), 1);
  expect_all_sides(t, 1.0);
  // Past the fourth side node the rays continue on the boundary lines, forbidden.
  int forbidden = 0;
  for (const TemplateNode& n : t.nodes)
    if (n.forbidden) {
      ++forbidden;
      const double r = n.point.norm();
      EXPECT_GT(r, 4 * (1 + 1e-12));
      EXPECT_NEAR(std::fmod(std::atan2(n.point.y(), n.point.x()) * 180 / M_PI + 360, 60), 0, 1e-9);
    }
  EXPECT_EQ(forbidden, 2 * (t.layers - 4));
}

TEST(ChamberTemplate, ANinetyDegreeCornerTakesRowsPinnedToTheSides) {
  const Corner k = corner(90, 5, 1, 4);
  const ChamberTemplate t = build(k.chamber, k.points);
  EXPECT_FALSE(t.lattice);
  EXPECT_TRUE(all_counter_clockwise(t));
  expect_pinned_to_the_sides(t, k);
  // No lattice fits 90° (one sector: 45° corners; two: 45° at S): some
  // triangle is not equilateral, and all lie in the quadrant.
  bool other = false;
  for (const TemplateTriangle& tr : t.triangles) {
    const auto s = sides(corners(t, tr));
    other = other || std::abs(s[0] - s[1]) > 1e-6 || std::abs(s[1] - s[2]) > 1e-6;
    for (const Vec2& p : corners(t, tr)) {
      EXPECT_GE(p.x(), -1e-9);
      EXPECT_GE(p.y(), -1e-9);
    }
  }
  EXPECT_TRUE(other);
}

TEST(ChamberTemplate, RightTriangleCornersAreSquareGridsOfOneSectorPerQuadrant) {
  // 90°: one sector, square cells; 135°: two sectors of 67.5° (rhombi of
  // scaled Jacobian 0.924, not one of 0.707); 180°: two square sectors.
  for (const auto& [degrees, sectors] : {std::pair<double, int>{90, 1}, {135, 2}, {180, 2}}) {
    SCOPED_TRACE(degrees);
    Corner k = corner(degrees, 4, 1, 3);
    k.chamber.triangle_shape = TriangleShape::kRight;
    const ChamberTemplate t = build(k.chamber, k.points);
    EXPECT_TRUE(t.lattice);
    EXPECT_TRUE(all_counter_clockwise(t));
    expect_pinned_to_the_sides(t, k);
    EXPECT_EQ(triangles_at_center(t), 2 * sectors);
    if (degrees == 90) {
      for (const TemplateTriangle& tr : t.triangles) {
        std::array<double, 3> a = angles_deg(corners(t, tr));
        std::sort(a.begin(), a.end());
        EXPECT_NEAR(a[0], 45, 1e-9);
        EXPECT_NEAR(a[2], 90, 1e-9);
      }
    }
  }
}

TEST(ChamberTemplate, ErrorsNameWhatIsWrong) {
  LocalChamber sideless;
  sideless.kind = SourceKind::kEdgePoint;
  sideless.size = 1, sideless.radius = 3;
  auto t = build_chamber_template(sideless, {Vec2(0, 0)});
  EXPECT_EQ(t.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(t.status().message(), "an edge-based chamber needs boundary nodes on both sides of its source");
  // Both sides leave the source the same way: no opening.
  Corner flat = corner(0, 2, 1, 3);
  t = build_chamber_template(flat.chamber, flat.points);
  EXPECT_EQ(t.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(t.status().message(), "degenerate opening 0 rad at the chamber's source");
  // R / s_l past the layer bound, and a lattice past the triangle bound.
  t = build_chamber_template(interior_chamber({0, 0}, 1, 1e6), {});
  EXPECT_EQ(t.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(t.status().message(), "the chamber has too many layers");
  t = build_chamber_template(interior_chamber({0, 0}, 1, 5e4), {});
  EXPECT_EQ(t.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(t.status().message().find("more than 8000000"), absl::string_view::npos) << t.status();
}

}  // namespace
}  // namespace bicameral
