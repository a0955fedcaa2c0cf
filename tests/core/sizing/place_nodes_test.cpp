// Tests for node placement by integrating 1/h along a curve.
#include "core/sizing/place_nodes.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/sizing/edge_size_law.h"

namespace bicameral {
namespace {

void expect_well_formed(const std::vector<double>& s, double length) {
  ASSERT_GE(s.size(), 2u);
  EXPECT_EQ(s.front(), 0.0);
  EXPECT_EQ(s.back(), length);
  for (std::size_t i = 1; i < s.size(); ++i) EXPECT_GT(s[i], s[i - 1]) << i;
}

TEST(PlaceNodes, UniformSizeGivesEqualSpacing) {
  const auto s = place_nodes(10.0, [](double) { return 0.3; }, {});
  ASSERT_TRUE(s.ok()) << s.status();
  expect_well_formed(*s, 10.0);
  ASSERT_EQ(s->size(), 34u);  // round(10/0.3) = 33 segments
  for (std::size_t i = 0; i < s->size(); ++i) EXPECT_NEAR((*s)[i], 10.0 * i / 33.0, 1e-12);
}

TEST(PlaceNodes, LinearSizeNodesAtEqualMetricLength) {
  // h(s) = 0.1 + 0.2 s: ∫_0^s 1/h = ln(h(s)/0.1)/0.2 in closed form.
  const auto h = [](double s) { return 0.1 + 0.2 * s; };
  const auto integral = [](double s) { return std::log((0.1 + 0.2 * s) / 0.1) / 0.2; };
  const auto s = place_nodes(20.0, h, {});
  ASSERT_TRUE(s.ok()) << s.status();
  expect_well_formed(*s, 20.0);
  const double total = integral(20.0);
  const long long n = std::llround(total);
  ASSERT_EQ(static_cast<long long>(s->size()) - 1, n);
  for (long long k = 0; k <= n; ++k) EXPECT_NEAR(integral((*s)[k]), total * k / n, 1e-9 * total) << k;
}

// ∫_0^L 1/h of the paper's Fig. 19 law in closed form, piece by piece.
double fig19_integral(double length) {
  const double s0 = 0.5, r = 5, sg = 8, g = std::log(1.4);
  const double c = (sg / 2 - s0) / (6 * r), b = c / r;
  const double disc = 4 * b * s0 - c * c;  // > 0: the arctan form
  const double root = std::sqrt(disc);
  const double stage1 = r / s0;
  const double stage2 = 2 / root * (std::atan((2 * b * 2 * r + c) / root) - std::atan(c / root));
  const double stage3 = std::log(sg / (sg / 2)) / g;
  const double reach = 3 * r + (sg / 2) / g;
  return stage1 + stage2 + stage3 + (length - reach) / sg;
}

TEST(PlaceNodes, PaperFig19LawOnAnEdgeOfLength100) {
  EdgeSizeLawParams p;
  p.local_size = 0.5;
  p.radius = 5;
  p.global_size = 8;
  const EdgeSizeLaw law = *EdgeSizeLaw::create(p);
  NodePlacementOptions opt;
  opt.breakpoints = {law.params().radius, law.stage_two_end(), law.reaches_global_at()};
  const auto s = place_nodes(100.0, [&](double x) { return law.size_at(x); }, opt);
  ASSERT_TRUE(s.ok()) << s.status();
  expect_well_formed(*s, 100.0);
  const double total = fig19_integral(100.0);
  EXPECT_EQ(static_cast<long long>(s->size()) - 1, std::llround(total)) << total;
  double near15 = 0, far = 0;
  for (std::size_t i = 1; i < s->size(); ++i) {
    const double seg = (*s)[i] - (*s)[i - 1];
    const double mid = 0.5 * ((*s)[i] + (*s)[i - 1]);
    EXPECT_NEAR(seg, law.size_at(mid), 0.1 * law.size_at(mid)) << "segment " << i << " at " << mid;
    if ((*s)[i] <= 5.0) {
      EXPECT_NEAR(seg, 0.5, 0.05);
    }
    if ((*s)[i - 1] < 15.0 && (*s)[i] > 15.0) near15 = seg;
    if (mid > 60.0) far = seg;
  }
  // The segment across x = 15 spans sizes ~3.0 to ~4.5 (h(15) = 4).
  EXPECT_NEAR(near15, 4.0, 0.6);
  EXPECT_NEAR(far, 8.0, 0.4);
}

TEST(PlaceNodes, EvenParityPicksTheCloserNeighbour) {
  NodePlacementOptions even;
  even.even = true;
  // T = 33.33: 34 keeps T/n closer to 1 than 32.
  auto s = place_nodes(10.0, [](double) { return 0.3; }, even);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->size() - 1, 34u);
  // T = 32.9: 32 is closer than 34.
  s = place_nodes(32.9, [](double) { return 1.0; }, even);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->size() - 1, 32u);
  // T = 0.7 rounds to 1: 0 is not allowed, so 2.
  s = place_nodes(0.7, [](double) { return 1.0; }, even);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->size() - 1, 2u);
  // min_segments 3 and T = 3.2: n = 3 is odd and 2 < 3, so 4.
  even.min_segments = 3;
  s = place_nodes(3.2, [](double) { return 1.0; }, even);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->size() - 1, 4u);
}

TEST(PlaceNodes, BreakpointsAtAJumpInSize) {
  // h = 0.1 on [0, 3), 1 on [3, 10]: T = 30 + 7 = 37 exactly.
  const auto h = [](double s) { return s < 3.0 ? 0.1 : 1.0; };
  NodePlacementOptions opt;
  opt.breakpoints = {3.0, -1.0, 50.0, 3.0};  // outside and duplicate values are ignored
  const auto with = place_nodes(10.0, h, opt);
  ASSERT_TRUE(with.ok()) << with.status();
  expect_well_formed(*with, 10.0);
  ASSERT_EQ(with->size() - 1, 37u);
  for (int k = 0; k <= 30; ++k) EXPECT_NEAR((*with)[k], 0.1 * k, 1e-12) << k;
  for (int k = 31; k <= 37; ++k) EXPECT_NEAR((*with)[k], 3.0 + (k - 30), 1e-12) << k;
  // Without the breakpoint the quadrature must find the jump itself: same
  // count, nodes within a small tolerance.
  const auto without = place_nodes(10.0, h, {});
  ASSERT_TRUE(without.ok()) << without.status();
  ASSERT_EQ(without->size() - 1, 37u);
  for (int k = 0; k <= 37; ++k) EXPECT_NEAR((*without)[k], (*with)[k], 1e-6) << k;
}

TEST(PlaceNodes, ClosedCurveMinimumSegments) {
  NodePlacementOptions opt;
  opt.min_segments = 3;
  const auto s = place_nodes(1.0, [](double) { return 5.0; }, opt);  // T = 0.2
  ASSERT_TRUE(s.ok());
  expect_well_formed(*s, 1.0);
  ASSERT_EQ(s->size(), 4u);
  EXPECT_NEAR((*s)[1], 1.0 / 3.0, 1e-12);
  EXPECT_NEAR((*s)[2], 2.0 / 3.0, 1e-12);
  // With the default, a tiny T still gives one segment.
  const auto one = place_nodes(1.0, [](double) { return 5.0; }, {});
  ASSERT_TRUE(one.ok());
  EXPECT_EQ(one->size(), 2u);
}

TEST(PlaceNodes, BudgetAndErrors) {
  NodePlacementOptions small;
  small.max_segments = 100;
  EXPECT_EQ(place_nodes(1.0, [](double) { return 1e-3; }, small).status().code(),
            absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(place_nodes(1.0, [](double) { return 1e-300; }, {}).status().code(),
            absl::StatusCode::kResourceExhausted);
  EXPECT_EQ(place_nodes(0.0, [](double) { return 1.0; }, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(place_nodes(NAN, [](double) { return 1.0; }, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(place_nodes(1.0, nullptr, {}).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(place_nodes(1.0, [](double s) { return s > 0.5 ? 0.0 : 1.0; }, {}).status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(place_nodes(1.0, [](double) { return NAN; }, {}).status().code(), absl::StatusCode::kInvalidArgument);
  NodePlacementOptions bad;
  bad.min_segments = 0;
  EXPECT_EQ(place_nodes(1.0, [](double) { return 1.0; }, bad).status().code(), absl::StatusCode::kInvalidArgument);
  bad.min_segments = 5;
  bad.max_segments = 4;
  EXPECT_EQ(place_nodes(1.0, [](double) { return 1.0; }, bad).status().code(), absl::StatusCode::kInvalidArgument);
  NodePlacementOptions nan_break;
  nan_break.breakpoints = {NAN};
  EXPECT_EQ(place_nodes(1.0, [](double) { return 1.0; }, nan_break).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(PlaceNodes, WildSizeFunctionTerminates) {
  // A noisy size (a different value at every call site) must not hang the
  // adaptive quadrature; the result is still a valid node list.
  const auto h = [](double s) { return 0.05 + 0.04 * std::sin(1e7 * s); };
  const auto s = place_nodes(1.0, h, {});
  ASSERT_TRUE(s.ok()) << s.status();
  expect_well_formed(*s, 1.0);
  EXPECT_GT(s->size(), 10u);
}

}  // namespace
}  // namespace bicameral
