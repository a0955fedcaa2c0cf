// Tests for the arc-length polyline helper.
#include "core/sizing/polyline.h"

#include <cmath>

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

TEST(Polyline3, CreateRejectsDegenerateInput) {
  EXPECT_EQ(Polyline3::create({}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Polyline3::create({{1, 2, 3}}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Polyline3::create({{1, 2, 3}, {1, 2, 3}}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(Polyline3::create({{0, 0, 0}, {NAN, 0, 0}}).status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral
