// Tests for core/quality/merge_quality.h.
#include "core/quality/merge_quality.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/quality/measure_quality.h"
#include "quality_test_meshes.h"

namespace bicameral {
namespace {

using testing::grid_triangles;
using testing::up;

// Columns widen with i, so sizes and ratios differ everywhere, also across
// the seam between the two faces.
double graded(int i) { return i + 0.15 * i * i; }
double target(const Vec3& p) { return 0.9 + 0.2 * p.x(); }

void expect_same_zone(const ZoneConformity& a, const ZoneConformity& b) {
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.conforming, b.conforming);
  EXPECT_NEAR(a.mean_ratio, b.mean_ratio, 1e-12);
  EXPECT_EQ(a.min_ratio, b.min_ratio);
  EXPECT_EQ(a.max_ratio, b.max_ratio);
}

void expect_same_metric(const MetricSummary& a, const MetricSummary& b, double half_bin) {
  EXPECT_EQ(a.count, b.count);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  EXPECT_NEAR(a.mean, b.mean, 1e-12);
  EXPECT_NEAR(a.p1, b.p1, half_bin + 1e-12);
  EXPECT_NEAR(a.p99, b.p99, half_bin + 1e-12);
}

TEST(MergeInto, TwoFacesEqualTheirUnion) {
  auto chamber = [](int i) { return i == 0; };
  const FaceMesh left = grid_triangles(0, 2, 3, graded, chamber);
  const FaceMesh right = grid_triangles(2, 5, 3, graded, chamber);
  const FaceMesh whole = grid_triangles(0, 5, 3, graded, chamber);
  QualityStats total;
  merge_into(total, measure_quality(left, target, up));
  EXPECT_TRUE(total.percentiles_exact);  // a copy so far
  merge_into(total, measure_quality(right, target, up));
  const QualityStats expect = measure_quality(whole, target, up);

  EXPECT_FALSE(total.percentiles_exact);
  EXPECT_EQ(total.elements, expect.elements);
  EXPECT_EQ(total.triangles, expect.triangles);
  EXPECT_EQ(total.inverted, expect.inverted);
  EXPECT_EQ(total.degenerate, expect.degenerate);
  expect_same_metric(total.triangle.min_angle_deg, expect.triangle.min_angle_deg, 0.05);
  expect_same_metric(total.triangle.max_angle_deg, expect.triangle.max_angle_deg, 0.05);
  expect_same_metric(total.triangle.gamma, expect.triangle.gamma, 0.0005);
  const MetricSummary& ar = expect.triangle.aspect_ratio;
  expect_same_metric(total.triangle.aspect_ratio, ar, 0.0005 * ar.max);
  EXPECT_EQ(total.triangle.min_angle_histogram.counts, expect.triangle.min_angle_histogram.counts);
  EXPECT_EQ(total.triangle.gamma_histogram.counts, expect.triangle.gamma_histogram.counts);
  // The 3 vertical edges at x = 2 are shared: counted once, and their two
  // sides become neighbour pairs.
  expect_same_zone(total.chamber, expect.chamber);
  expect_same_zone(total.far_field, expect.far_field);
  EXPECT_EQ(total.neighbour_pairs, expect.neighbour_pairs);
  EXPECT_EQ(total.max_neighbour_size_ratio, expect.max_neighbour_size_ratio);
  EXPECT_GT(total.max_neighbour_size_ratio, 1.0);
  EXPECT_EQ(total.seams.size(), expect.seams.size() + 3);  // seam edges stay recorded
}

TEST(MergeInto, SeamInAChamberOnOneSideCountsAsChamber) {
  // The chamber is column 2, in the right face only: the shared edges at
  // x = 2 are chamber edges of the union.
  auto chamber = [](int i) { return i == 2; };
  QualityStats total;
  merge_into(total, measure_quality(grid_triangles(0, 2, 2, graded, chamber), target, up));
  merge_into(total, measure_quality(grid_triangles(2, 4, 2, graded, chamber), target, up));
  const QualityStats expect = measure_quality(grid_triangles(0, 4, 2, graded, chamber), target, up);
  EXPECT_EQ(total.chamber.edges, expect.chamber.edges);
  EXPECT_EQ(total.chamber.conforming, expect.chamber.conforming);
  EXPECT_NEAR(total.chamber.mean_ratio, expect.chamber.mean_ratio, 1e-12);
  EXPECT_EQ(total.far_field.edges, expect.far_field.edges);
  EXPECT_EQ(total.far_field.conforming, expect.far_field.conforming);
  EXPECT_NEAR(total.far_field.mean_ratio, expect.far_field.mean_ratio, 1e-12);
  EXPECT_EQ(total.neighbour_pairs, expect.neighbour_pairs);
}

TEST(MergeInto, EmptyFacesChangeNothing) {
  const QualityStats face = measure_quality(grid_triangles(0, 2, 2, graded, testing::no_chamber), target, up);
  QualityStats total;
  merge_into(total, face);
  merge_into(total, QualityStats{});
  EXPECT_TRUE(total.percentiles_exact);
  EXPECT_EQ(total.elements, face.elements);
  EXPECT_EQ(total.triangle.min_angle_deg.p1, face.triangle.min_angle_deg.p1);
  EXPECT_EQ(total.far_field.edges, face.far_field.edges);
}

TEST(MergeInto, TriangleAndQuadFacesKeepTheirOwnSummaries) {
  FaceMesh quad;
  quad.element_type = ElementType::kQuad;
  quad.nodes = {Vec3(10, 0, 0), Vec3(11, 0, 0), Vec3(11, 1, 0), Vec3(10, 1, 0)};
  quad.elements = {0, 1, 2, 3};
  QualityStats total;
  merge_into(total, measure_quality(grid_triangles(0, 1, 1, graded, testing::no_chamber), target, up));
  merge_into(total, measure_quality(quad, target, up));
  EXPECT_EQ(total.elements, 3u);
  EXPECT_EQ(total.triangles, 2u);
  EXPECT_EQ(total.quads, 1u);
  EXPECT_EQ(total.quad.scaled_jacobian.count, 1u);
  EXPECT_NEAR(total.quad.scaled_jacobian.p1, 1.0, 1e-12);  // copied, then clamped to [min, max]
  EXPECT_EQ(total.triangle.min_angle_deg.count, 2u);
}

}  // namespace
}  // namespace bicameral
