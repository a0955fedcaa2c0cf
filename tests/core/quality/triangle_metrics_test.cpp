// Tests for core/quality/triangle_metrics.h.
#include "core/quality/triangle_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;
const Vec3 kUp(0, 0, 1);

TEST(TriangleMetrics, EquilateralIsIdeal) {
  const TriangleMetrics m = triangle_metrics(Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(1, std::sqrt(3.0), 0), kUp);
  EXPECT_FALSE(m.degenerate);
  EXPECT_FALSE(m.inverted);
  EXPECT_NEAR(m.min_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(m.max_angle_deg, 60.0, 1e-12);
  EXPECT_NEAR(m.gamma, 1.0, 1e-14);
  EXPECT_NEAR(m.aspect_ratio, 1.0, 1e-14);
  EXPECT_NEAR(m.area, std::sqrt(3.0), 1e-14);
}

TEST(TriangleMetrics, RightIsoscelesMatchesTheSineFormula) {
  const TriangleMetrics m = triangle_metrics(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), kUp);
  EXPECT_NEAR(m.min_angle_deg, 45.0, 1e-12);
  EXPECT_NEAR(m.max_angle_deg, 90.0, 1e-12);
  // gamma = 4 sinA sinB sinC / (sinA + sinB + sinC) with A = B = 45°, C = 90°.
  const double s45 = std::sin(kPi / 4), s90 = 1.0;
  const double gamma = 4 * s45 * s45 * s90 / (s45 + s45 + s90);
  EXPECT_NEAR(m.gamma, gamma, 1e-14);
  EXPECT_NEAR(m.gamma, 2.0 / (1.0 + std::sqrt(2.0)), 1e-14);
  // aspect = √3·l_max² / (4·area) = √3·2 / 2.
  EXPECT_NEAR(m.aspect_ratio, std::sqrt(3.0), 1e-14);
}

TEST(TriangleMetrics, ShapeIsIndependentOfPlacementAndScale) {
  const TriangleMetrics a = triangle_metrics(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.3, 0.7, 0), kUp);
  // Same triangle scaled by 1000, rotated into the plane x = 5 (normal +x).
  const TriangleMetrics b = triangle_metrics(Vec3(5, 0, 0), Vec3(5, 1000, 0), Vec3(5, 300, 700), Vec3(1, 0, 0));
  EXPECT_FALSE(b.inverted);
  EXPECT_NEAR(a.min_angle_deg, b.min_angle_deg, 1e-10);
  EXPECT_NEAR(a.max_angle_deg, b.max_angle_deg, 1e-10);
  EXPECT_NEAR(a.gamma, b.gamma, 1e-12);
  EXPECT_NEAR(a.aspect_ratio, b.aspect_ratio, 1e-12);
  EXPECT_NEAR(b.area, 1e6 * a.area, 1e-6);
}

TEST(TriangleMetrics, OpposingReferenceNormalMeansInverted) {
  const TriangleMetrics m = triangle_metrics(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1));
  EXPECT_TRUE(m.inverted);
  EXPECT_FALSE(m.degenerate);
  const TriangleMetrics no_reference = triangle_metrics(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3::Zero());
  EXPECT_FALSE(no_reference.inverted);
}

TEST(TriangleMetrics, CollinearOrRepeatedNodesAreDegenerate) {
  const TriangleMetrics collinear = triangle_metrics(Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(3, 3, 3), kUp);
  EXPECT_TRUE(collinear.degenerate);
  EXPECT_FALSE(collinear.inverted);
  EXPECT_EQ(collinear.gamma, 0.0);
  const TriangleMetrics repeated = triangle_metrics(Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(4, 0, 0), kUp);
  EXPECT_TRUE(repeated.degenerate);
  const TriangleMetrics nan = triangle_metrics(Vec3(std::nan(""), 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), kUp);
  EXPECT_TRUE(nan.degenerate);
  // A thin but real sliver is not degenerate.
  const TriangleMetrics sliver = triangle_metrics(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, 1e-6, 0), kUp);
  EXPECT_FALSE(sliver.degenerate);
  EXPECT_GT(sliver.aspect_ratio, 1e5);
}

}  // namespace
}  // namespace bicameral
