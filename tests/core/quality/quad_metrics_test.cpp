// Tests for core/quality/quad_metrics.h.
#include "core/quality/quad_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec3 kUp(0, 0, 1);

TEST(QuadMetrics, SquareIsIdeal) {
  const QuadMetrics m = quad_metrics({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 2, 0), Vec3(0, 2, 0)}, kUp);
  EXPECT_FALSE(m.degenerate);
  EXPECT_FALSE(m.inverted);
  EXPECT_NEAR(m.scaled_jacobian, 1.0, 1e-15);
  EXPECT_NEAR(m.min_angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(m.max_angle_deg, 90.0, 1e-12);
  EXPECT_NEAR(m.skew_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.warp_deg, 0.0, 1e-12);
  EXPECT_NEAR(m.area, 4.0, 1e-14);
}

TEST(QuadMetrics, Rhombus60HasScaledJacobianSin60) {
  const double c = std::cos(kPi / 3), s = std::sin(kPi / 3);
  const QuadMetrics m = quad_metrics({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1 + c, s, 0), Vec3(c, s, 0)}, kUp);
  EXPECT_NEAR(m.scaled_jacobian, s, 1e-14);
  EXPECT_NEAR(m.min_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(m.max_angle_deg, 120.0, 1e-12);
  // The mid-lines of a parallelogram run along its sides: 60° apart.
  EXPECT_NEAR(m.skew_deg, 30.0, 1e-12);
  EXPECT_NEAR(m.warp_deg, 0.0, 1e-12);
}

TEST(QuadMetrics, LiftedNodeGivesAnalyticWarp) {
  const double h = 0.3;
  const QuadMetrics m = quad_metrics({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, h), Vec3(0, 1, 0)}, kUp);
  // Split along 0–2: normals (0, −h, 1) and (−h, 0, 1), cos = 1/(1+h²).
  // Split along 1–3: normals (−h, −h, 1) and (0, 0, 1), cos = 1/√(1+2h²),
  // which is the smaller angle since (1+h²)² > 1+2h².
  const double expected = std::acos(1.0 / (1.0 + h * h)) * 180.0 / kPi;
  EXPECT_GT(m.warp_deg, 0.0);
  EXPECT_NEAR(m.warp_deg, expected, 1e-10);
  EXPECT_FALSE(m.inverted);
}

TEST(QuadMetrics, ReflexCornerGivesNegativeScaledJacobian) {
  // Arrow head: node 2 pushed inside, past the diagonal 1–3.
  const QuadMetrics m = quad_metrics({Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0, 2, 0)}, kUp);
  EXPECT_FALSE(m.degenerate);
  EXPECT_FALSE(m.inverted);
  // At node 2 the edges (−0.5, 1.5) and (1.5, −0.5) meet at acos(−0.6),
  // turning clockwise: a reflex interior angle, SJ = −sin = −0.8.
  EXPECT_NEAR(m.scaled_jacobian, -0.8, 1e-14);
  EXPECT_GT(m.max_angle_deg, 180.0);
  EXPECT_NEAR(m.max_angle_deg, 360.0 - std::acos(-0.6) * 180.0 / kPi, 1e-10);
}

TEST(QuadMetrics, OpposingReferenceNormalMeansInverted) {
  const QuadMetrics m = quad_metrics({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)}, Vec3(0, 0, -1));
  EXPECT_TRUE(m.inverted);
  EXPECT_NEAR(m.scaled_jacobian, -1.0, 1e-15);
}

TEST(QuadMetrics, CollapsedQuadsAreDegenerate) {
  EXPECT_TRUE(quad_metrics({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)}, kUp).degenerate);
  EXPECT_TRUE(quad_metrics({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)}, kUp).degenerate);
}

}  // namespace
}  // namespace bicameral
