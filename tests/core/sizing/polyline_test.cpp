// Tests for the arc-length polyline helper.
#include "core/sizing/polyline.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

Polyline3 l_shape() {
  // (0,0,0) → (10,0,0) → (10,10,0), length 20; a duplicate point is dropped.
  return *Polyline3::create({{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {10, 10, 0}});
}

TEST(Polyline3, LengthAndPointAt) {
  const Polyline3 p = l_shape();
  EXPECT_EQ(p.points().size(), 3u);
  EXPECT_DOUBLE_EQ(p.length(), 20.0);
  EXPECT_TRUE(p.point_at(0).isApprox(Vec3(0, 0, 0)));
  EXPECT_TRUE(p.point_at(5).isApprox(Vec3(5, 0, 0)));
  EXPECT_TRUE(p.point_at(10).isApprox(Vec3(10, 0, 0)));
  EXPECT_TRUE(p.point_at(13).isApprox(Vec3(10, 3, 0)));
  EXPECT_TRUE(p.point_at(-1).isApprox(Vec3(0, 0, 0)));
  EXPECT_TRUE(p.point_at(99).isApprox(Vec3(10, 10, 0)));
  EXPECT_TRUE(p.tangent_at(3).isApprox(Vec3(1, 0, 0)));
  EXPECT_TRUE(p.tangent_at(15).isApprox(Vec3(0, 1, 0)));
  EXPECT_TRUE(p.tangent_at(20).isApprox(Vec3(0, 1, 0)));
}

TEST(Polyline3, Nearest) {
  const Polyline3 p = l_shape();
  auto q = p.nearest(Vec3(4, -2, 0));
  EXPECT_DOUBLE_EQ(q.s, 4.0);
  EXPECT_DOUBLE_EQ(q.distance, 2.0);
  q = p.nearest(Vec3(13, 7, 1));
  EXPECT_DOUBLE_EQ(q.s, 17.0);
  EXPECT_NEAR(q.distance, std::sqrt(10.0), 1e-12);
  EXPECT_TRUE(q.point.isApprox(Vec3(10, 7, 0)));
  q = p.nearest(Vec3(-3, -4, 0));
  EXPECT_DOUBLE_EQ(q.s, 0.0);
  EXPECT_DOUBLE_EQ(q.distance, 5.0);
}

TEST(Polyline3, FirstArcAtDistanceFromTheStart) {
  const Polyline3 p = l_shape();
  EXPECT_NEAR(*p.first_arc_at_distance(Vec3(0, 0, 0), 5.0), 5.0, 1e-12);
  // Around the corner: (10, y) with 100 + y² = 144.
  EXPECT_NEAR(*p.first_arc_at_distance(Vec3(0, 0, 0), 12.0), 10.0 + std::sqrt(44.0), 1e-12);
  // Never reached: the far end is at distance √200 ≈ 14.14.
  EXPECT_FALSE(p.first_arc_at_distance(Vec3(0, 0, 0), 15.0).has_value());
  // Already outside at the start.
  EXPECT_DOUBLE_EQ(*p.first_arc_at_distance(Vec3(0, 5, 0), 3.0), 0.0);
}

TEST(Polyline3, FirstArcAtDistanceBothWaysFromAnInteriorSource) {
  const Polyline3 p = l_shape();
  const Vec3 source(10, 0, 0);  // the corner, at s = 10
  const double s = p.nearest(source).s;
  EXPECT_DOUBLE_EQ(s, 10.0);
  EXPECT_NEAR(*p.first_arc_at_distance(source, 4.0, s, Polyline3::Walk::kForward), 14.0, 1e-12);
  EXPECT_NEAR(*p.first_arc_at_distance(source, 4.0, s, Polyline3::Walk::kBackward), 6.0, 1e-12);
  // From inside a segment.
  EXPECT_NEAR(*p.first_arc_at_distance(Vec3(10, 3, 0), 2.0, 13.0, Polyline3::Walk::kBackward), 11.0, 1e-12);
  EXPECT_NEAR(*p.first_arc_at_distance(Vec3(10, 3, 0), 5.0, 13.0, Polyline3::Walk::kBackward), 6.0, 1e-12);
  EXPECT_FALSE(p.first_arc_at_distance(Vec3(10, 3, 0), 12.0, 13.0, Polyline3::Walk::kBackward).has_value());
  EXPECT_NEAR(*p.first_arc_at_distance(Vec3(0, 0, 0), 12.0, 20.0, Polyline3::Walk::kBackward), 20.0, 1e-12);
}

TEST(Polyline3, ArcOnAFinelyTessellatedCircle) {
  // Quarter circle of radius 50; from its start, the chord to angle θ is
  // 2·50·sin(θ/2), so distance 30 is first reached at θ = 2 asin(0.3).
  std::vector<Vec3> pts;
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double t = 0.5 * M_PI * i / n;
    pts.emplace_back(50 * std::cos(t), 50 * std::sin(t), 0);
  }
  const Polyline3 p = *Polyline3::create(pts);
  EXPECT_NEAR(p.length(), 25 * M_PI, 1e-3);
  const double s = *p.first_arc_at_distance(pts.front(), 30.0);
  EXPECT_NEAR(s, 50 * 2 * std::asin(0.3), 1e-3);
  EXPECT_NEAR((p.point_at(s) - pts.front()).norm(), 30.0, 1e-9);
}

// A hole of radius 1.5 tessellated by 13 chords, as the CAD corpus's bracket
// has it: every curve point lies on the circle (the circles through any
// three of its vertices are the circle itself), at the vertices it is the
// vertex, and it is at most the chord's sag off the chord.
TEST(Polyline3, CurvePointsOfAPolygonLieOnItsCircumcircle) {
  const double r = 1.5, pi = std::acos(-1.0);
  const Vec3 centre(15, 15, 2);
  // In a tilted plane, so that no coordinate is special.
  const Vec3 u = Vec3(1, 1, 0).normalized(), v = Vec3(-1, 1, 1).normalized();
  std::vector<Vec3> points;
  for (int k = 0; k <= 13; ++k) {
    const double a = 2 * pi * (k % 13) / 13;
    points.push_back(centre + r * (std::cos(a) * u + std::sin(a) * v));
  }
  auto line = Polyline3::create(points);
  ASSERT_TRUE(line.ok()) << line.status();
  const double sag = r * (1 - std::cos(pi / 13));
  double worst_off_chord = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double s = line->length() * k / 1000.0;
    const Vec3 q = line->curve_point_at(s);
    EXPECT_NEAR((q - centre).norm(), r, 1e-12) << "s = " << s;
    EXPECT_NEAR((q - centre).dot(u.cross(v)), 0, 1e-12);
    worst_off_chord = std::max(worst_off_chord, (q - line->point_at(s)).norm());
  }
  EXPECT_LE(worst_off_chord, sag + 1e-12);
  EXPECT_GE(worst_off_chord, 0.99 * sag);  // the chords' midpoints were reached
  for (std::size_t k = 0; k < points.size(); ++k)
    EXPECT_LE((line->curve_point_at(line->cumulative()[k]) - points[k]).norm(), 1e-12);
}

// A straight run stays on itself; where it meets an arc tangentially, the
// last straight chord, which follows in part the circle through its ends
// and the arc's first node, bends by under half the arc's chord sag; past
// the arc's first chord, and at the open end (one circle), the nodes lie on
// the arc.
TEST(Polyline3, CurvePointsOfAStraightRunIntoAnArc) {
  const double pi = std::acos(-1.0), r = 4;
  std::vector<Vec3> points = {{-3, 0, 0}, {-2, 0, 0}, {-1, 0, 0}, {0, 0, 0}};
  const int arcs = 8;  // a quarter circle of radius 4 about (0, 4)
  for (int k = 1; k <= arcs; ++k) {
    const double a = 0.5 * pi * k / arcs;
    points.push_back(Vec3(r * std::sin(a), r - r * std::cos(a), 0));
  }
  auto line = Polyline3::create(points);
  ASSERT_TRUE(line.ok()) << line.status();
  const double arc_sag = r * (1 - std::cos(0.25 * pi / arcs));
  for (int k = 0; k <= 300; ++k) {
    const double s = line->cumulative()[2] * k / 300.0;  // the first two chords
    EXPECT_LE((line->curve_point_at(s) - line->point_at(s)).norm(), 1e-12) << "s = " << s;
  }
  for (int k = 0; k <= 100; ++k) {
    const double s = line->cumulative()[2] + (line->cumulative()[3] - line->cumulative()[2]) * k / 100.0;
    EXPECT_LE((line->curve_point_at(s) - line->point_at(s)).norm(), 0.5 * arc_sag) << "s = " << s;
  }
  for (int k = 0; k <= 100; ++k) {  // past the arc's first chord the nodes are on the arc
    const double s = line->cumulative()[4] + (line->length() - line->cumulative()[4]) * k / 100.0;
    EXPECT_NEAR((line->curve_point_at(s) - Vec3(0, r, 0)).norm(), r, 1e-12) << "s = " << s;
  }
}

TEST(Polyline3, CreateRejectsDegenerateInput) {
  EXPECT_EQ(Polyline3::create({}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Polyline3::create({{1, 2, 3}}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Polyline3::create({{1, 2, 3}, {1, 2, 3}}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Polyline3::create({{0, 0, 0}, {NAN, 0, 0}}).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral
