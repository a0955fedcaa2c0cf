// Tests for the bicameral edge size law (DESIGN.md §3), including the paper's
// Fig. 19 case: s_g = 8, s0 = 0.5, R = 5, beta = 1.4.
#include "core/sizing/edge_size_law.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

EdgeSizeLaw make(double s0, double r, double sg, StageTwoLaw law = StageTwoLaw::kParabolic,
                 TransitionScheme scheme = TransitionScheme::kStaged) {
  EdgeSizeLawParams p;
  p.local_size = s0;
  p.radius = r;
  p.global_size = sg;
  p.law = law;
  p.scheme = scheme;
  absl::StatusOr<EdgeSizeLaw> law_or = EdgeSizeLaw::create(p);
  EXPECT_TRUE(law_or.ok()) << law_or.status();
  return *law_or;
}

// Central difference; h small enough for the smooth stages, large enough
// for double rounding.
double slope(const EdgeSizeLaw& law, double x, double h = 1e-6) {
  return (law.size_at(x + h) - law.size_at(x - h)) / (2 * h);
}

TEST(EdgeSizeLaw, PaperFig19Values) {
  const EdgeSizeLaw law = make(0.5, 5, 8);
  for (double x = 0; x <= 5; x += 0.25) EXPECT_DOUBLE_EQ(law.size_at(x), 0.5) << x;
  EXPECT_NEAR(law.size_at(15), 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(law.stage_two_end(), 15);
  const double reach = 15 + 4 / std::log(1.4);  // 26.888 for the paper's case
  EXPECT_NEAR(law.reaches_global_at(), reach, 1e-12);
  EXPECT_NEAR(reach, 26.888, 1e-3);
  EXPECT_LT(law.size_at(reach - 0.01), 8.0);
  EXPECT_NEAR(law.size_at(reach), 8.0, 1e-12);
  for (double x = reach; x < 200; x += 3.7) EXPECT_DOUBLE_EQ(law.size_at(x), 8.0) << x;
  EXPECT_DOUBLE_EQ(law.size_at(INFINITY), 8.0);
}

TEST(EdgeSizeLaw, PaperParabolaCoefficientsAndEndSlopes) {
  const double s0 = 0.5, r = 5, sg = 8;
  const EdgeSizeLaw law = make(s0, r, sg);
  // The paper's b, c (DESIGN §3) and the general form with s_e = s_g/2.
  EXPECT_NEAR(law.parabola_b(), (sg - 2 * s0) / (12 * r * r), 1e-15);
  EXPECT_NEAR(law.parabola_c(), (sg - 2 * s0) / (12 * r), 1e-15);
  const double c = law.parabola_c();
  // g(0) = s0, g'(0) = c; g(2R) = s_g/2, g'(2R) = 4bR + c = 5c.
  EXPECT_NEAR(law.size_at(r + 1e-12), s0, 1e-9);
  EXPECT_NEAR(slope(law, r + 1e-3, 1e-4), c + 2 * law.parabola_b() * 1e-3, 1e-7);
  EXPECT_NEAR(law.size_at(3 * r), sg / 2, 1e-12);
  EXPECT_NEAR(slope(law, 3 * r - 1e-3, 1e-4), 5 * c - 2 * law.parabola_b() * 1e-3, 1e-7);
  EXPECT_NEAR(5 * c, 0.583333333333, 1e-9);
  // Stage III rises at ln(beta).
  EXPECT_NEAR(slope(law, 20), std::log(1.4), 1e-8);
  // Monotone non-decreasing everywhere.
  double prev = 0;
  for (double x = 0; x < 40; x += 0.01) {
    EXPECT_GE(law.size_at(x), prev - 1e-15);
    prev = law.size_at(x);
  }
}

TEST(EdgeSizeLaw, LinearAndGeometricLawsShareEndValues) {
  const EdgeSizeLaw lin = make(0.5, 5, 8, StageTwoLaw::kLinear);
  const EdgeSizeLaw geo = make(0.5, 5, 8, StageTwoLaw::kGeometric);
  for (const EdgeSizeLaw* law : {&lin, &geo}) {
    EXPECT_NEAR(law->size_at(5 + 1e-12), 0.5, 1e-9);
    EXPECT_NEAR(law->size_at(15), 4.0, 1e-12);
    EXPECT_NEAR(law->reaches_global_at(), 15 + 4 / std::log(1.4), 1e-12);
  }
  EXPECT_NEAR(lin.size_at(10), 2.25, 1e-12);
  EXPECT_NEAR(geo.size_at(10), std::sqrt(0.5 * 4.0), 1e-12);
  EXPECT_NEAR(slope(lin, 12), 3.5 / 10, 1e-8);
  EXPECT_NEAR(geo.size_at(11) / geo.size_at(10), geo.size_at(12) / geo.size_at(11), 1e-12);
}

TEST(EdgeSizeLaw, SwitchAtHalfGlobalSize) {
  // Just below s_g/2: the paper's law, end value s_g/2, stage III non-empty.
  const EdgeSizeLaw below = make(3.99, 5, 8);
  EXPECT_DOUBLE_EQ(below.stage_two_end_size(), 4.0);
  EXPECT_GT(below.reaches_global_at(), 15.0);
  // At and above s_g/2 (mild): straight to s_g over 2R, no stage III.
  for (double s0 : {4.0, 5.0, 7.9}) {
    const EdgeSizeLaw mild = make(s0, 5, 8);
    EXPECT_DOUBLE_EQ(mild.stage_two_end_size(), 8.0);
    EXPECT_DOUBLE_EQ(mild.reaches_global_at(), 15.0);
    EXPECT_NEAR(mild.size_at(15), 8.0, 1e-12);
    double prev = s0;
    for (double x = 0; x < 30; x += 0.05) {
      const double h = mild.size_at(x);
      EXPECT_GE(h, prev - 1e-15);
      EXPECT_LE(h, 8.0 + 1e-12);  // no overshoot above s_g
      prev = h;
    }
  }
}

TEST(EdgeSizeLaw, ReverseControlDecreasesMonotonicallyToGlobal) {
  // The data README's case: s_g = 2, local 8, R = 20.
  for (StageTwoLaw l : {StageTwoLaw::kParabolic, StageTwoLaw::kLinear, StageTwoLaw::kGeometric}) {
    const EdgeSizeLaw law = make(8, 20, 2, l);
    EXPECT_TRUE(law.is_reverse());
    EXPECT_DOUBLE_EQ(law.size_at(20), 8.0);
    EXPECT_NEAR(law.size_at(60), 2.0, 1e-12);
    EXPECT_DOUBLE_EQ(law.reaches_global_at(), 60.0);
    double prev = 8.0;
    for (double x = 0; x < 100; x += 0.1) {
      const double h = law.size_at(x);
      EXPECT_LE(h, prev + 1e-15);
      EXPECT_GE(h, 2.0 - 1e-12);  // never dips below s_g
      prev = h;
    }
  }
}

TEST(EdgeSizeLaw, ImmediateScheme) {
  const double g = std::log(1.4);
  const EdgeSizeLaw up = make(0.5, 5, 8, StageTwoLaw::kParabolic, TransitionScheme::kImmediate);
  EXPECT_DOUBLE_EQ(up.stage_two_end(), 5.0);
  EXPECT_DOUBLE_EQ(up.size_at(5), 0.5);
  EXPECT_NEAR(up.size_at(9), 0.5 + 4 * g, 1e-12);
  EXPECT_NEAR(up.reaches_global_at(), 5 + 7.5 / g, 1e-12);
  EXPECT_DOUBLE_EQ(up.size_at(5 + 7.5 / g + 1), 8.0);
  // Reverse: the same slope, downward, clamped at s_g.
  const EdgeSizeLaw down = make(8, 20, 2, StageTwoLaw::kParabolic, TransitionScheme::kImmediate);
  EXPECT_NEAR(down.size_at(25), 8 - 5 * g, 1e-12);
  EXPECT_NEAR(down.reaches_global_at(), 20 + 6 / g, 1e-12);
  EXPECT_DOUBLE_EQ(down.size_at(20 + 6 / g + 0.5), 2.0);
}

TEST(EdgeSizeLaw, ChamberFunctionIsLinearAndContinuous) {
  EdgeSizeLawParams p;
  p.local_size = 0.5;
  p.radius = 5;
  p.global_size = 8;
  p.chamber_end_size = 1.0;
  const absl::StatusOr<EdgeSizeLaw> law = EdgeSizeLaw::create(p);
  ASSERT_TRUE(law.ok()) << law.status();
  EXPECT_DOUBLE_EQ(law->size_at(0), 0.5);
  EXPECT_DOUBLE_EQ(law->size_at(2.5), 0.75);
  EXPECT_DOUBLE_EQ(law->size_at(5), 1.0);
  EXPECT_NEAR(law->size_at(5 + 1e-9), 1.0, 1e-9);
  EXPECT_NEAR(law->size_at(15), 4.0, 1e-12);
  EXPECT_NEAR(law->parabola_c(), 3.0 / 30.0, 1e-15);
}

TEST(EdgeSizeLaw, ContinuousAtStageJoins) {
  for (StageTwoLaw l : {StageTwoLaw::kParabolic, StageTwoLaw::kLinear, StageTwoLaw::kGeometric}) {
    for (double s0 : {0.1, 0.5, 4.0, 6.0, 20.0}) {
      const EdgeSizeLaw law = make(s0, 3, 8, l);
      for (double x : {3.0, 9.0, law.reaches_global_at()}) {
        EXPECT_NEAR(law.size_at(x - 1e-9), law.size_at(x + 1e-9), 1e-7) << s0 << " " << x;
      }
    }
  }
}

TEST(EdgeSizeLaw, NegativeAndNanDistanceEvaluateAtSource) {
  const EdgeSizeLaw law = make(0.5, 5, 8);
  EXPECT_DOUBLE_EQ(law.size_at(-3), 0.5);
  EXPECT_DOUBLE_EQ(law.size_at(NAN), 0.5);
}

TEST(EdgeSizeLaw, CreateRejectsBadFieldsByName) {
  const auto err = [](EdgeSizeLawParams p) { return EdgeSizeLaw::create(p).status(); };
  EdgeSizeLawParams good;
  good.local_size = 1;
  good.radius = 1;
  good.global_size = 2;
  ASSERT_TRUE(EdgeSizeLaw::create(good).ok());
  struct Case {
    const char* field;
    EdgeSizeLawParams p;
  };
  std::vector<Case> cases;
  EdgeSizeLawParams p = good;
  p.local_size = 0;
  cases.push_back({"local_size", p});
  p = good;
  p.radius = -1;
  cases.push_back({"radius", p});
  p = good;
  p.global_size = NAN;
  cases.push_back({"global_size", p});
  p = good;
  p.beta = 1.0;
  cases.push_back({"beta", p});
  p = good;
  p.chamber_end_size = 0.0;
  cases.push_back({"chamber_end_size", p});
  p = good;
  p.law = static_cast<StageTwoLaw>(42);
  cases.push_back({"law", p});
  p = good;
  p.scheme = static_cast<TransitionScheme>(42);
  cases.push_back({"scheme", p});
  for (const Case& c : cases) {
    const absl::Status s = err(c.p);
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument) << c.field;
    EXPECT_NE(s.message().find(c.field), std::string::npos) << s.message();
  }
}

}  // namespace
}  // namespace bicameral
