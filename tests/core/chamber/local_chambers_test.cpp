// Local chambers through the real pipeline (prepare_surface + mesh_face) on
// the sample parts and on small polygon plates: the targets.
// Each case prints its chamber statistics (run the binary to read them);
// with BICAMERAL_CHAMBER_SVG_DIR set it also draws the chamber region.
#include <gtest/gtest.h>

#include "core/chamber/local_chamber.h"
#include "core/sizing/chamber_layers.h"
#include "tests/core/chamber/chamber_test_support.h"

namespace bicameral {
namespace {

using testing::chamber_stats;
using testing::ChamberStats;
using testing::control;
using testing::describe;

constexpr double kSqrt3 = 1.7320508075688772;

std::vector<Vec2> regular_polygon(int n, double radius) {
  std::vector<Vec2> p;
  for (int i = 0; i < n; ++i) p.push_back(radius * Vec2(std::cos(2 * M_PI * i / n), std::sin(2 * M_PI * i / n)));
  return p;
}

struct Case {
  const char* name;
  Surface surface;
  double global_size;
  std::vector<LocalControl> controls;
  Vec3 source;
  double target;          // chamber target size (s_l)
  double share_50 = 0.95; // the target unless noted
  Vec2 lo, hi;            // drawing window
};

// Runs a case: every face valid, then the chamber targets of face 0.
ChamberStats check(const Case& c) {
  auto m = testing::run(c.surface, c.global_size, c.controls);
  EXPECT_FALSE(m.faces.empty());
  if (m.faces.empty()) return {};
  for (const auto& f : m.faces) testing::expect_valid_face(*m.prepared, f);
  const ChamberStats s = chamber_stats(m.faces[0].mesh, c.source, [&](const Vec3&) { return c.target; });
  std::printf("[chamber] %-10s %s; face min angle %.2f, residual conformity %.3f\n", c.name, describe(s).c_str(),
              m.faces[0].quality.triangle.min_angle_deg.min, m.faces[0].quality.far_field.share());
  testing::maybe_write_svg(m.faces[0].mesh, c.name, c.lo, c.hi);
  EXPECT_GT(s.elements, 0u);
  EXPECT_GE(s.min_angle, 30.0);
  EXPECT_GE(s.share_50, c.share_50);
  EXPECT_GE(s.share_length, 0.95);
  // The outermost layer lies within one layer thickness (√3/2·s_l) of R.
  const double R = c.controls[0].radius, t = kSqrt3 / 2 * c.target;
  EXPECT_GE(s.outer_min, R - t);
  EXPECT_LE(s.outer_max, R + t);
  return s;
}

const Surface& plate() {
  static const Surface s = testing::sample("plate.msh");
  return s;
}

TEST(LocalChambers, InteriorPointIsSixEquilateralTrianglesThenRings) {
  const ChamberStats s = check({"interior", plate(), 8.0, {control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5)},
                                {50, 50, 0}, 0.5, 0.95, {43, 43}, {57, 57}});
  // Exactly equilateral: the lattice was never smoothed.
  EXPECT_NEAR(s.min_angle, 60.0, 1e-6);
}

TEST(LocalChambers, EdgeInteriorPoint) {
  check({"edge", plate(), 8.0, {control(SourceKind::kEdgePoint, {50, 0, 0}, 0.5, 5)}, {50, 0, 0}, 0.5, 0.95,
         {43, -1}, {57, 7}});
}

TEST(LocalChambers, Corner60) {
  check({"corner60", testing::polygon_plate({{0, 0}, {40, 0}, {20, 20 * kSqrt3}}), 8.0,
         {control(SourceKind::kFaceVertex, {0, 0, 0}, 0.5, 5)}, {0, 0, 0}, 0.5, 0.95, {-1, -1}, {7, 7}});
}

// A 90° corner cannot hold one triangle lattice (the lattices of its two
// sides are 30° apart), so the rows pattern meets them along the diagonal
// with dislocations; the compass search of relax_chambers takes the share
// from 0.899 to 0.968.
TEST(LocalChambers, Corner90) {
  check({"corner90", plate(), 8.0, {control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 5)}, {100, 0, 0}, 0.5, 0.95,
         {93, -1}, {101, 7}});
}

// The seam's defects cost a few triangles per layer, so the share rises
// with the layer count (20 layers: 0.990).
TEST(LocalChambers, Corner90WithTwentyLayers) {
  check({"corner90-20", plate(), 8.0, {control(SourceKind::kFaceVertex, {100, 0, 0}, 0.5, 10)}, {100, 0, 0}, 0.5,
         0.95, {88, -1}, {101, 12}});
}

TEST(LocalChambers, Corner135) {
  check({"corner135", testing::polygon_plate(regular_polygon(8, 30)), 8.0,
         {control(SourceKind::kFaceVertex, {30, 0, 0}, 0.5, 5)}, {30, 0, 0}, 0.5, 0.95, {23, -6}, {31, 6}});
}

TEST(LocalChambers, Corner270) {
  check({"corner270", testing::polygon_plate({{0, 0}, {60, 0}, {60, 30}, {30, 30}, {30, 60}, {0, 60}}), 8.0,
         {control(SourceKind::kFaceVertex, {30, 30, 0}, 0.5, 5)}, {30, 30, 0}, 0.5, 0.95, {24, 24}, {36, 36}});
}

// A wedge of opening alpha at the origin (sides along 0 and alpha, closed
// by an arc of radius 30 in steps of at most 20°, none at 180°: that arc
// point would be collinear with the origin and the first side's end).
Surface wedge_plate(double alpha_deg) {
  std::vector<Vec2> p{{0, 0}};
  int steps = static_cast<int>(std::ceil(alpha_deg / 20));
  while (alpha_deg > 180 && std::abs(std::remainder(180 * steps / alpha_deg, 1.0)) < 1e-6) ++steps;
  for (int i = 0; i <= steps; ++i) {
    const double a = alpha_deg * M_PI / 180 * i / steps;
    p.push_back(30 * Vec2(std::cos(a), std::sin(a)));
  }
  return testing::polygon_plate(p);
}

// Corners across the CAD range: every face valid, the face's worst angle
// at least the corner's own or 35° (issue 5's target), and from 45° up the
// chamber's triangles at the 95% >= 50° (measured 98.9-100%).
// Below 45° the chamber stops at the tip (1 to 4 triangles: with the sides
// spaced s_l, the first fronts' chords are shorter than their sides and
// every strip holds a sliver, which the advance refuses) and the residual
// meshes the wedge.
TEST(LocalChambers, CornerAnglesAcrossTheCadRange) {
  for (double alpha : {20.0, 30.0, 45.0, 75.0, 100.0, 120.0, 150.0, 200.0, 240.0, 300.0, 330.0}) {
    SCOPED_TRACE(alpha);
    auto m = testing::run(wedge_plate(alpha), 8.0, {control(SourceKind::kFaceVertex, {0, 0, 0}, 0.5, 5)});
    ASSERT_EQ(m.faces.size(), 1u);
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    const ChamberStats s = chamber_stats(m.faces[0].mesh, {0, 0, 0}, [](const Vec3&) { return 0.5; });
    std::printf("[chamber] corner %3.0f: %s; face min angle %.2f\n", alpha, describe(s).c_str(),
                m.faces[0].quality.triangle.min_angle_deg.min);
    EXPECT_GE(m.faces[0].quality.triangle.min_angle_deg.min, std::min(alpha, 35.0) - 1e-6);
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    if (alpha >= 45) {
      EXPECT_GE(s.share_50, 0.95);
      EXPECT_GE(s.min_angle, std::min(alpha, 45.0) - 1e-6);
      EXPECT_GE(s.outer_max, 5 - kSqrt3 / 2 * 0.5);
    }
  }
}

TEST(LocalChambers, ReverseChamberCoarserThanGlobal) {
  check({"reverse", plate(), 2.0, {control(SourceKind::kFacePoint, {50, 50, 0}, 8, 20)}, {50, 50, 0}, 8, 0.95,
         {25, 25}, {75, 75}});
}

TEST(LocalChambers, CollidingInteriorChambersStopForBoth) {
  // The pair ((40,50), (52,50), R 5) is 2 apart: both reach R. The
  // pair 7 apart overlaps by 3: both stop where they meet, with a gap.
  for (double second : {52.0, 47.0}) {
    const Vec3 a(40, 50, 0), b(second, 50, 0);
    auto m = testing::run(plate(), 8.0, {control(SourceKind::kFacePoint, a, 0.5, 5),
                                         control(SourceKind::kFacePoint, b, 0.5, 5)});
    ASSERT_EQ(m.faces.size(), 1u);
    const FaceMesh& f = m.faces[0].mesh;
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    testing::maybe_write_svg(f, second == 52 ? "collide" : "collide-tight", {33, 43}, {second + 7, 57});
    const double mid = 0.5 * (a.x() + b.x());
    for (const Vec3& src : {a, b}) {
      const double side = src.x() < mid ? 1 : -1;  // elements on src's side of the middle
      const Vec3 other = src == a ? b : a;
      const ChamberStats s = chamber_stats(f, src, [](const Vec3&) { return 0.5; },
                                           [&](const Vec3& c) { return (c - src).norm() < (c - other).norm(); });
      std::printf("[chamber] collide %.0f/%.0f at %.0f: %s\n", a.x(), b.x(), src.x(), describe(s).c_str());
      EXPECT_GE(s.min_angle, 30.0);
      EXPECT_GE(s.share_50, 0.95);
      EXPECT_GE(s.share_length, 0.95);
      EXPECT_LE(s.reach, 5 + kSqrt3 / 4);
      for (std::size_t e = 0; e < f.element_count(); ++e) {
        if (f.zones[e] != Zone::kChamber) continue;
        const Vec3 c = (f.nodes[f.elements[3 * e]] + f.nodes[f.elements[3 * e + 1]] + f.nodes[f.elements[3 * e + 2]]) / 3;
        if ((c - src).norm() < (c - (src == a ? b : a)).norm()) {
          EXPECT_GT(side * (mid - c.x()), 0.0);
        }
      }
    }
    // A clear gap between the two clusters (the residual fills it).
    double gap = INFINITY;
    for (std::size_t e = 0; e < f.element_count(); ++e)
      for (std::size_t g = 0; g < f.element_count(); ++g) {
        if (f.zones[e] != Zone::kChamber || f.zones[g] != Zone::kChamber) continue;
        const Vec3& p = f.nodes[f.elements[3 * e]];
        const Vec3& q = f.nodes[f.elements[3 * g]];
        if ((p - a).norm() < (p - b).norm() && (q - b).norm() < (q - a).norm()) gap = std::min(gap, (p - q).norm());
      }
    EXPECT_GE(gap, 0.3);
  }
}

TEST(LocalChambers, FibonacciLayersEndAtR) {
  LocalControl fib = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 10);
  fib.layer_function = LayerFunction::kFibonacci;
  fib.layer_count = 6;
  auto m = testing::run(plate(), 8.0, {fib});
  ASSERT_EQ(m.faces.size(), 1u);
  testing::expect_valid_face(*m.prepared, m.faces[0]);
  LocalChamber lc;
  lc.radius = 10, lc.size = 0.5, lc.layer_function = LayerFunction::kFibonacci, lc.layer_count = 6;
  const ChamberLayers layers = *chamber_layers(layer_request(lc));
  // Laid as rows (chamber_layers.h): layers 2..6 in 2, 3, 2, 2, 2 rows of
  // ratio at most 1.35, 20 nodes each, inside r_1 a hexagonal core.
  const auto plan = polar_rows_plan(layers);
  ASSERT_TRUE(plan.has_value());
  EXPECT_EQ(plan->nodes, 20);
  EXPECT_EQ(plan->core_rings, 3);
  EXPECT_EQ(plan->rows.size(), 12u);
  // Target: the rows' spacing at the edge's radius.
  auto target = [&](const Vec3& p) { return polar_rows_spacing(*plan, layers, (p - Vec3(50, 50, 0)).norm()); };
  const ChamberStats s = chamber_stats(m.faces[0].mesh, {50, 50, 0}, target);
  std::printf("[chamber] fibonacci  %s\n", describe(s).c_str());
  testing::maybe_write_svg(m.faces[0].mesh, "fibonacci", {38, 38}, {62, 62});
  // The targets. One row per layer (Fibonacci layers are ~1.7 times
  // thicker each) had 65% at 50°.
  EXPECT_GE(s.min_angle, 30.0);
  EXPECT_GE(s.share_50, 0.95);
  EXPECT_GE(s.share_length, 0.95);
  // Every layer radius is a front: some chamber node on each.
  const FaceMesh& f = m.faces[0].mesh;
  for (double r : layers.radii) {
    bool on = false;
    for (std::size_t i = 0; i < f.nodes.size() && !on; ++i) on = std::abs((f.nodes[i] - Vec3(50, 50, 0)).norm() - r) < 1e-6;
    EXPECT_TRUE(on) << "no node on the front of radius " << r;
  }
  // The outermost front is the last layer radius, within its thickness (4).
  EXPECT_GE(s.outer_min, 10 - 4);
  EXPECT_LE(s.outer_max, 10 + 4);
}

TEST(LocalChambers, RightTrianglesOnRequest) {
  LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5);
  c.triangle_shape = TriangleShape::kRight;
  auto m = testing::run(plate(), 8.0, {c});
  ASSERT_EQ(m.faces.size(), 1u);
  testing::expect_valid_face(*m.prepared, m.faces[0]);
  const FaceMesh& f = m.faces[0].mesh;
  std::size_t chamber = 0;
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    ++chamber;
    EXPECT_NEAR(testing::min_angle(f, e), 45.0, 1e-6);
  }
  EXPECT_GT(chamber, 300u);  // about πR² / (h²/2) = 314
}

TEST(LocalChambers, VertexSharedByThreeFacesGetsAChamberInEach) {
  auto m = testing::run(testing::sample("box.msh"), 5.0, {control(SourceKind::kFaceVertex, {0, 0, 0}, 0.5, 5)});
  int with_chamber = 0;
  for (const auto& f : m.faces) {
    testing::expect_valid_face(*m.prepared, f);
    const ChamberStats s = chamber_stats(f.mesh, {0, 0, 0}, [](const Vec3&) { return 0.5; });
    if (s.elements == 0) continue;
    ++with_chamber;
    EXPECT_GE(s.min_angle, 30.0);
    EXPECT_GE(s.share_length, 0.95);
  }
  EXPECT_EQ(with_chamber, 3);
}

TEST(LocalChambers, SharedEdgePointGetsAChamberInBothFaces) {
  auto m = testing::run(testing::sample("l_bracket.msh"), 5.0, {control(SourceKind::kEdgePoint, {40, 0, 0}, 0.5, 5)});
  ASSERT_EQ(m.faces.size(), 2u);
  std::map<std::int64_t, Vec3> shared;
  int common = 0;
  for (const auto& f : m.faces) {
    testing::expect_valid_face(*m.prepared, f);
    const ChamberStats s = chamber_stats(f.mesh, {40, 0, 0}, [](const Vec3&) { return 0.5; });
    std::printf("[chamber] l_bracket face %d: %s\n", f.mesh.face_id, describe(s).c_str());
    EXPECT_GE(s.share_50, 0.95);
    EXPECT_GE(s.share_length, 0.95);
    for (std::size_t i = 0; i < f.mesh.node_ids.size(); ++i) {
      auto [it, fresh] = shared.emplace(f.mesh.node_ids[i], f.mesh.nodes[i]);
      if (!fresh) {
        ++common;
        EXPECT_EQ(it->second, f.mesh.nodes[i]);
      }
    }
  }
  EXPECT_GT(common, 20);  // the shared edge's nodes, refined around the point
}

TEST(LocalChambers, InteriorPointNearTheBoundaryIsTruncated) {
  auto m = testing::run(plate(), 8.0, {control(SourceKind::kFacePoint, {50, 3, 0}, 0.5, 5)});
  ASSERT_EQ(m.faces.size(), 1u);
  testing::expect_valid_face(*m.prepared, m.faces[0]);
  const FaceMesh& f = m.faces[0].mesh;
  const ChamberStats s = chamber_stats(f, {50, 3, 0}, [](const Vec3&) { return 0.5; });
  EXPECT_GT(s.elements, 300u);
  EXPECT_GE(s.share_50, 0.95);
  for (std::size_t e = 0; e < f.element_count(); ++e) {
    if (f.zones[e] != Zone::kChamber) continue;
    for (int k = 0; k < 3; ++k) EXPECT_GT(f.nodes[f.elements[3 * e + k]].y(), 0.25);  // clear of the edge
  }
}

TEST(LocalChambers, CurvedHoleBoundaryAndLinearSizeFunctionStayValid) {
  // Not among the target cases: a source on the plate's hole (its
  // sides curve) and a graded chamber (g linear from 0.5 to 1.5).
  auto hole = testing::run(testing::sample("plate_hole.msh"), 6.0, {control(SourceKind::kEdgePoint, {60, 55, 0}, 0.5, 5)});
  for (const auto& f : hole.faces) testing::expect_valid_face(*hole.prepared, f);
  const ChamberStats s = chamber_stats(hole.faces.at(0).mesh, {60, 55, 0}, [](const Vec3&) { return 0.5; });
  std::printf("[chamber] hole edge  %s\n", describe(s).c_str());
  EXPECT_GE(s.min_angle, 30.0);
  for (SourceKind kind : {SourceKind::kFacePoint, SourceKind::kFaceVertex}) {
    LocalControl c = control(kind, kind == SourceKind::kFacePoint ? Vec3(50, 50, 0) : Vec3(100, 0, 0), 0.5, 10);
    c.chamber_end_size = 1.5;
    auto m = testing::run(plate(), 8.0, {c});
    ASSERT_EQ(m.faces.size(), 1u);
    testing::expect_valid_face(*m.prepared, m.faces[0]);
    const ChamberStats g = chamber_stats(m.faces[0].mesh, c.location,
                                         [&](const Vec3& p) { return 0.5 + 0.1 * std::min(10.0, (p - c.location).norm()); });
    std::printf("[chamber] graded %s %s\n", kind == SourceKind::kFacePoint ? "face  " : "vertex", describe(g).c_str());
    EXPECT_GT(g.elements, 0u);
    EXPECT_GE(g.min_angle, 30.0);
  }
}

TEST(LocalChambers, SquareZone) {
  LocalControl c = control(SourceKind::kFacePoint, {50, 50, 0}, 0.5, 5);
  c.shape = ChamberShape::kSquare;
  auto m = testing::run(plate(), 8.0, {c});
  ASSERT_EQ(m.faces.size(), 1u);
  testing::expect_valid_face(*m.prepared, m.faces[0]);
  const FaceMesh& f = m.faces[0].mesh;
  double reach = 0;
  for (std::size_t e = 0; e < f.element_count(); ++e)
    if (f.zones[e] == Zone::kChamber)
      for (int k = 0; k < 3; ++k) {
        const Vec3 d = f.nodes[f.elements[3 * e + k]] - Vec3(50, 50, 0);
        reach = std::max({reach, std::abs(d.x()), std::abs(d.y())});
      }
  EXPECT_GT(reach, 5 - kSqrt3 / 4);
  EXPECT_LE(reach, 5 + kSqrt3 / 4);
}

}  // namespace
}  // namespace bicameral

namespace bicameral {
namespace {

TEST(LocalChambers, CurvedFaceEdgePointAndInteriorPoint) {
  // The quarter cylinder (R 50, height 60): chambers are laid in its chart.
  const Surface curved = testing::sample("curved_plate.msh");
  for (const LocalControl& c : {control(SourceKind::kEdgePoint, {50, 0, 30}, 0.5, 5),
                                control(SourceKind::kFacePoint, {50 * std::cos(0.6), 50 * std::sin(0.6), 30}, 0.5, 5)}) {
    auto m = testing::run(curved, 5.0, {c});
    ASSERT_EQ(m.faces.size(), 1u);
    EXPECT_EQ(m.faces[0].quality.inverted, 0u);
    EXPECT_EQ(m.faces[0].quality.degenerate, 0u);
    const ChamberStats s = chamber_stats(m.faces[0].mesh, c.location, [](const Vec3&) { return 0.5; });
    std::printf("[chamber] curved %s %s\n", c.kind == SourceKind::kEdgePoint ? "edge" : "face", describe(s).c_str());
    EXPECT_GT(s.elements, 0u);
    EXPECT_GE(s.min_angle, 30.0);
  }
}

}  // namespace
}  // namespace bicameral
