// File: residual_size_field_test.cpp
// The residual size field: loop-node values kept, beta-gradedness on a
// sampled grid, no leak through a slot (geodesic, not Euclidean, distance),
// the min with the analytic field, and the error contract.
#include "core/residual/residual_size_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

constexpr double kBeta = 1.4;

// Mean length of the two segments at each loop node.
std::vector<double> segment_spacing(const PlanarDomain& d) {
  std::vector<double> s(d.points.size(), 1.0);
  for (const auto& loop : d.loops) {
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2& p = d.points[loop[k]];
      s[loop[k]] = 0.5 * ((d.points[loop[(k + 1) % n]] - p).norm() + (d.points[loop[(k + n - 1) % n]] - p).norm());
    }
  }
  return s;
}

TEST(ResidualSizeField, KeepsTheSpacingAtLoopNodes) {
  // Outer loop at 4, a hole at 0.5: both are graded on their own loop, so
  // every node keeps its spacing.
  PlanarDomain d = testing::square_domain(100, UniformSizeField2(4));
  testing::add_circle_loop(&d, {50, 50}, 5, 63, true);
  const std::vector<double> spacing = segment_spacing(d);
  const absl::StatusOr<ResidualSizeField> f = build_residual_size_field(d, spacing, nullptr, 8, kBeta);
  ASSERT_TRUE(f.ok()) << f.status();
  for (std::size_t v = 0; v < d.points.size(); ++v)
    EXPECT_NEAR(f->size_at(d.points[v]), spacing[v], 1e-9 * spacing[v]) << "node " << v;
  // Far from the hole the outer loop governs: 10 from two sides, 4 + 10 g.
  // Linear interpolation across the ridge between the two sides' cones
  // (background triangles about 2h wide) errs on the fine side, by < 15%.
  const double far = 4 + 10 * std::log(kBeta);
  EXPECT_LE(f->size_at({90, 10}), far * 1.01);
  EXPECT_GE(f->size_at({90, 10}), far * 0.85);
  EXPECT_LE(f->size_at({50, 57}), 0.5 + std::log(kBeta) * 2.0 * 1.05);
}

// Sampled on a grid, neighbouring samples differ by at most ln(beta) times
// their distance, up to the linear interpolation's error (15%), and the
// sampled H-shock is within beta + 10% (the bound).
TEST(ResidualSizeField, IsBetaGradedOnAGrid) {
  PlanarDomain d = testing::l_shape(100, UniformSizeField2(2));
  std::vector<double> spacing = segment_spacing(d);
  for (std::size_t v = 0; v < d.points.size(); ++v)
    if (d.points[v].y() < 1e-9) spacing[v] = 0.25;  // a fine bottom edge: a strong source
  const absl::StatusOr<ResidualSizeField> f = build_residual_size_field(d, spacing, nullptr, 10, kBeta);
  ASSERT_TRUE(f.ok()) << f.status();
  const auto inside = [](const Vec2& p) { return p.x() > 0 && p.y() > 0 && p.x() < 100 && p.y() < 100 && !(p.x() > 50 && p.y() > 50); };
  const double step = 0.7, g = std::log(kBeta);
  double worst_grad = 0, worst_shock = 1;
  for (double x = 0.35; x < 100; x += step) {
    for (double y = 0.35; y < 100; y += step) {
      const Vec2 p(x, y);
      if (!inside(p)) continue;
      const double hp = f->size_at(p);
      for (const Vec2& q : {Vec2(x + step, y), Vec2(x, y + step)}) {
        if (!inside(q)) continue;
        const double hq = f->size_at(q);
        worst_grad = std::max(worst_grad, std::fabs(hp - hq) / step);
        // BHF shock of the edge pq with a geometric size law.
        const double r = std::max(hp / hq, hq / hp);
        const double l = std::fabs(hp - hq) > 1e-12 ? step * (hp - hq) / (hp * hq * std::log(hp / hq)) : step / hp;
        worst_shock = std::max(worst_shock, std::pow(r, 1.0 / l));
      }
    }
  }
  std::printf("[ figures  ] L-shape field: max |grad h| %.4f (ln beta %.4f), max sampled H-shock %.4f (beta %.2f)\n",
              worst_grad, g, worst_shock, kBeta);
  EXPECT_LE(worst_grad, 1.15 * g);
  EXPECT_LE(worst_shock, kBeta * 1.10);
}

TEST(ResidualSizeField, DoesNotLeakThroughASlot) {
  // A wall (a thin rectangular hole) from x = 2 to 98 at y in [48, 50].
  // Only the bottom edge is fine (0.5); everything else is at s_g = 50.
  PlanarDomain d = testing::square_domain(100, UniformSizeField2(2));
  testing::add_polygon_loop(&d, {{2, 48}, {2, 50}, {98, 50}, {98, 48}}, UniformSizeField2(1));  // clockwise
  std::vector<double> spacing(d.points.size(), 50.0);
  for (std::size_t v = 0; v < d.points.size(); ++v)
    if (d.points[v].y() < 1e-9) spacing[v] = 0.5;
  const absl::StatusOr<ResidualSizeField> f = build_residual_size_field(d, spacing, nullptr, 50, kBeta);
  ASSERT_TRUE(f.ok()) << f.status();
  const double g = std::log(kBeta);
  // Below the wall the straight distance to the bottom edge governs.
  EXPECT_NEAR(f->size_at({50, 40}), 0.5 + g * 40, 0.03 * (0.5 + g * 40));
  // Above it the path goes around an end of the wall: up x = 2 to the
  // corner (2, 50), then across (48 to the right, 2 up).
  const Vec2 p(50, 52);
  const double geodesic = 50 + std::sqrt(48.0 * 48 + 2 * 2);
  const double euclid = 0.5 + g * 52;
  const double got = f->size_at(p);
  std::printf("[ figures  ] above the wall: field %.3f, geodesic law %.3f, Euclidean law would give %.3f\n", got,
              0.5 + g * geodesic, euclid);
  EXPECT_NEAR(got, 0.5 + g * geodesic, 0.05 * (0.5 + g * geodesic));
  EXPECT_GT(got, 1.5 * euclid);
}

TEST(ResidualSizeField, TakesTheMinWithTheAnalyticField) {
  const PlanarDomain d = testing::square_domain(100, UniformSizeField2(4));
  const testing::CornerGradedSizeField analytic({50, 50}, 0.3, 0.2, 8);
  const absl::StatusOr<ResidualSizeField> f = build_residual_size_field(d, segment_spacing(d), &analytic, 8, kBeta);
  ASSERT_TRUE(f.ok()) << f.status();
  EXPECT_NEAR(f->size_at({50, 50}), 0.3, 1e-12);
  EXPECT_NEAR(f->size_at({55, 50}), 1.3, 1e-12);
  EXPECT_NEAR(f->residual_size_at({50, 50}), 8.0, 1e-9);
}

TEST(ResidualSizeField, RejectsBadInput) {
  const PlanarDomain d = testing::square_domain(10, UniformSizeField2(1));
  const std::vector<double> ok(d.points.size(), 1.0);
  EXPECT_EQ(build_residual_size_field(d, {1.0}, nullptr, 8, kBeta).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(build_residual_size_field(d, ok, nullptr, 0, kBeta).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(build_residual_size_field(d, ok, nullptr, 8, 1.0).status().code(), absl::StatusCode::kInvalidArgument);
  std::vector<double> bad = ok;
  bad[3] = -1;
  EXPECT_EQ(build_residual_size_field(d, bad, nullptr, 8, kBeta).status().code(), absl::StatusCode::kInvalidArgument);
  CancelToken cancelled;
  cancelled.cancel();
  EXPECT_EQ(build_residual_size_field(d, ok, nullptr, 8, kBeta, &cancelled).status().code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace bicameral
