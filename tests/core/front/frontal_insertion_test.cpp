// File: frontal_insertion_test.cpp
// Frontal refinement of a boundary CDT: sizes, Delaunay property, bounds.
#include "core/front/frontal_insertion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/front/constrained_delaunay.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

struct Fixture {
  PlanarDomain domain;
  Triangulation tri;
  std::vector<double> vsize;
};

Fixture make(double side, double h) {
  Fixture s;
  UniformSizeField2 f(h);
  s.domain = testing::square_with_hole(side, side / 5, f);
  EXPECT_TRUE(build_constrained_delaunay(s.domain, &s.tri).ok());
  s.vsize.assign(s.tri.num_vertices(), h);
  return s;
}

TEST(RefineFrontal, TrianglesMatchTheSizeAndStayDelaunay) {
  Fixture s = make(60, 2.0);
  UniformSizeField2 f(2.0);
  FrontalStats stats;
  ASSERT_TRUE(refine_frontal(&s.tri, &s.vsize, f, FrontalOptions{}, nullptr, &stats).ok());
  EXPECT_EQ(stats.inserted, static_cast<std::size_t>(s.tri.num_vertices()) - s.domain.points.size() - 4);
  int alive = 0, small = 0;
  for (int t = 0; t < s.tri.num_slots(); ++t) {
    if (!s.tri.alive(t)) continue;
    ++alive;
    const auto& tr = s.tri.tri(t);
    const Vec2 &a = s.tri.point(tr.v[0]), &b = s.tri.point(tr.v[1]), &c = s.tri.point(tr.v[2]);
    ASSERT_EQ(orient2d(a, b, c), Orientation::kPositive);
    // Circumradius R = abc / (4 area).
    const double r = (a - b).norm() * (b - c).norm() * (c - a).norm() / (2 * signed_area2(a, b, c));
    small += r / 2.0 < FrontalOptions{}.accept_ratio;
    for (int i = 0; i < 3; ++i) {
      const int u = tr.n[i];
      if (u < 0) continue;
      EXPECT_NE(incircle(a, b, c, s.tri.point(s.tri.vertex(u, s.tri.edge_to(u, t)))), Orientation::kPositive);
    }
  }
  EXPECT_GT(small, 0.99 * alive);
  EXPECT_GT(alive, 0.9 * (3600 - 3.1416 * 144) / (std::sqrt(3.0) / 4 * 4));
}

TEST(RefineFrontal, VertexBoundIsResourceExhausted) {
  Fixture s = make(60, 1.0);
  UniformSizeField2 f(1.0);
  FrontalOptions opt;
  opt.max_vertices = 1000;
  EXPECT_EQ(refine_frontal(&s.tri, &s.vsize, f, opt, nullptr).code(), absl::StatusCode::kResourceExhausted);
  EXPECT_LE(s.tri.num_vertices(), 1000);
}

class NanField final : public SizeField2 {
 public:
  double size_at(const Vec2& p) const override { return p.y() > 30 ? std::numeric_limits<double>::quiet_NaN() : 2.0; }
};

TEST(RefineFrontal, NonFiniteSizeIsInvalidArgument) {
  Fixture s = make(60, 2.0);
  NanField f;
  EXPECT_EQ(refine_frontal(&s.tri, &s.vsize, f, FrontalOptions{}, nullptr).code(), absl::StatusCode::kInvalidArgument);
}

TEST(RefineFrontal, CancelIsPolled) {
  Fixture s = make(60, 1.0);
  UniformSizeField2 f(1.0);
  CancelToken token;
  token.cancel();
  EXPECT_EQ(refine_frontal(&s.tri, &s.vsize, f, FrontalOptions{}, &token).code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace bicameral
