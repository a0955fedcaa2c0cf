// Tests for core/quality/measure_quality.h.
#include "core/quality/measure_quality.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/quality/quality_json.h"
#include "core/quality/triangle_metrics.h"
#include "tests/core/thread_runner.h"
#include "quality_test_meshes.h"

namespace bicameral {
namespace {

using testing::grid_triangles;
using testing::no_chamber;
using testing::unit_spacing;
using testing::up;

double unit_target(const Vec3&) { return 1.0; }

FaceMesh single_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
  FaceMesh m;
  m.nodes = {a, b, c};
  m.node_ids = {10, 11, 12};
  m.elements = {0, 1, 2};
  m.zones = {Zone::kResidual};
  return m;
}

TEST(MeasureQuality, EquilateralFace) {
  const FaceMesh m = single_triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0.5, std::sqrt(0.75), 0));
  const QualityStats s = measure_quality(m, unit_target, up);
  EXPECT_EQ(s.elements, 1u);
  EXPECT_EQ(s.triangles, 1u);
  EXPECT_EQ(s.quads, 0u);
  EXPECT_EQ(s.inverted, 0u);
  EXPECT_EQ(s.degenerate, 0u);
  const MetricSummary& a = s.triangle.min_angle_deg;
  EXPECT_EQ(a.count, 1u);
  for (double v : {a.min, a.p1, a.mean, a.p99, a.max}) EXPECT_NEAR(v, 60.0, 1e-12);
  EXPECT_NEAR(s.triangle.gamma.min, 1.0, 1e-14);
  EXPECT_NEAR(s.triangle.aspect_ratio.max, 1.0, 1e-14);
  EXPECT_EQ(s.triangle.gamma_histogram.counts.back(), 1u);
  // 60° is a bin edge; whichever side rounding puts it, it is in that bin.
  const Histogram& h = s.triangle.min_angle_histogram;
  EXPECT_EQ(h.counts[static_cast<std::size_t>(h.bin_of(a.min))], 1u);
  EXPECT_EQ(h.total(), 1u);
  // Three unit edges against a unit target, all on the open boundary.
  EXPECT_EQ(s.far_field.edges, 3u);
  EXPECT_EQ(s.far_field.conforming, 3u);
  EXPECT_EQ(s.seams.size(), 3u);
  EXPECT_EQ(s.neighbour_pairs, 0u);
  EXPECT_TRUE(s.percentiles_exact);
}

TEST(MeasureQuality, OpposingNormalCountsInverted) {
  const FaceMesh m = single_triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  const QualityStats s = measure_quality(m, unit_target, [](const Vec3&) { return Vec3(0, 0, -1); });
  EXPECT_EQ(s.inverted, 1u);
  EXPECT_EQ(s.degenerate, 0u);
  EXPECT_EQ(s.triangle.min_angle_deg.count, 1u);  // its shape is still measured
}

TEST(MeasureQuality, DegenerateAndInvalidElementsAreCountedNotMeasured) {
  FaceMesh m = single_triangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0));
  m.nodes.emplace_back(2, 0, 0);                // collinear with nodes 0 and 1
  m.node_ids.push_back(13);
  m.elements.insert(m.elements.end(), {0, 1, 3});  // zero area
  m.elements.insert(m.elements.end(), {0, 1, 7});  // node 7 does not exist
  const QualityStats s = measure_quality(m, unit_target, up);
  EXPECT_EQ(s.elements, 3u);
  EXPECT_EQ(s.degenerate, 2u);
  EXPECT_EQ(s.inverted, 0u);
  EXPECT_EQ(s.triangle.min_angle_deg.count, 1u);
  EXPECT_NEAR(s.triangle.min_angle_deg.min, 45.0, 1e-12);
  // The degenerate element has no size: edge 0–1 is no neighbour pair.
  EXPECT_EQ(s.neighbour_pairs, 0u);
}

TEST(MeasureQuality, ConformityOnAStructuredGridIsExact) {
  // 3 × 2 unit cells, column 0 in a chamber. Target 0.8: axis edges have
  // ratio 1.25 (conforming), diagonals √2/0.8 ≈ 1.77 (not).
  const FaceMesh m = grid_triangles(0, 3, 2, unit_spacing, [](int i) { return i == 0; });
  const QualityStats s = measure_quality(m, [](const Vec3&) { return 0.8; }, up);
  // Edges touching column 0: 3 horizontal, 4 vertical (x = 0 and x = 1), 2 diagonals.
  EXPECT_EQ(s.chamber.edges, 9u);
  EXPECT_EQ(s.chamber.conforming, 7u);
  // All 23 unique edges: 9 horizontal + 8 vertical + 6 diagonals.
  EXPECT_EQ(s.chamber.edges + s.far_field.edges, 23u);
  EXPECT_EQ(s.far_field.conforming, 10u);
  EXPECT_NEAR(s.chamber.share(), 7.0 / 9.0, 1e-15);
  EXPECT_DOUBLE_EQ(s.chamber.min_ratio, 1.25);
  EXPECT_DOUBLE_EQ(s.far_field.max_ratio, std::sqrt(2.0) / 0.8);
  EXPECT_NEAR(s.chamber.mean_ratio, (7 * 1.25 + 2 * std::sqrt(2.0) / 0.8) / 9, 1e-14);
  EXPECT_EQ(s.unsized_edges, 0u);
  // 13 interior edges, each between two equal triangles; 10 boundary seams.
  EXPECT_EQ(s.neighbour_pairs, 13u);
  EXPECT_NEAR(s.max_neighbour_size_ratio, 1.0, 1e-15);
  EXPECT_EQ(s.seams.size(), 10u);
  EXPECT_TRUE(s.seams.contains({0, 1}));
  EXPECT_TRUE(s.seams.at({0, 1000}).chamber);
  EXPECT_FALSE(s.seams.at({3, 1003}).chamber);
}

TEST(MeasureQuality, UnsizedEdgesAreLeftOut) {
  const FaceMesh m = grid_triangles(0, 1, 1, unit_spacing, no_chamber);
  // No size below y = 0.25: only edge (0,0)–(1,0) is unsized.
  const QualityStats s = measure_quality(m, [](const Vec3& p) { return p.y() < 0.25 ? 0.0 : 1.0; }, up);
  EXPECT_EQ(s.unsized_edges, 1u);
  EXPECT_EQ(s.far_field.edges, 4u);
}

TEST(MeasureQuality, NeighbourSizeRatioOfTwoTriangles) {
  FaceMesh m;
  // Shared edge (0,0)–(1,0); apexes give areas 0.5 and 2.
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0.3, -4, 0)};
  m.node_ids = {0, 1, 2, 3};
  m.elements = {0, 1, 2, 0, 3, 1};
  const QualityStats s = measure_quality(m, unit_target, up);
  EXPECT_EQ(s.inverted, 0u);
  EXPECT_EQ(s.neighbour_pairs, 1u);
  EXPECT_NEAR(s.max_neighbour_size_ratio, std::sqrt(2.0 / 0.5), 1e-14);
}

TEST(MeasureQuality, PercentilesAreExactNearestRank) {
  // 200 triangles of different shapes: apex heights 0.05 .. 10.
  FaceMesh m;
  std::vector<double> min_angles;
  for (int k = 0; k < 200; ++k) {
    const double x = 3.0 * k, h = 0.05 * (1 + (k * 37) % 200);
    const Vec3 a(x, 0, 0), b(x + 1, 0, 0), c(x + 0.4, h, 0);
    const int base = static_cast<int>(m.nodes.size());
    m.nodes.insert(m.nodes.end(), {a, b, c});
    m.elements.insert(m.elements.end(), {base, base + 1, base + 2});
    min_angles.push_back(triangle_metrics(a, b, c, Vec3(0, 0, 1)).min_angle_deg);
  }
  const QualityStats s = measure_quality(m, unit_target, up);
  std::sort(min_angles.begin(), min_angles.end());
  EXPECT_EQ(s.triangle.min_angle_deg.p1, min_angles[1]);    // rank ceil(2) = 2
  EXPECT_EQ(s.triangle.min_angle_deg.p99, min_angles[197]);  // rank 198
  EXPECT_EQ(s.triangle.min_angle_deg.min, min_angles.front());
  EXPECT_EQ(s.triangle.min_angle_deg.max, min_angles.back());
}

TEST(MeasureQuality, QuadFace) {
  FaceMesh m;
  m.element_type = ElementType::kQuad;
  for (int j = 0; j <= 2; ++j)
    for (int i = 0; i <= 2; ++i) m.nodes.emplace_back(i, j, 0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i;
      m.elements.insert(m.elements.end(), {a, a + 1, a + 4, a + 3});
    }
  const QualityStats s = measure_quality(m, unit_target, up);
  EXPECT_EQ(s.quads, 4u);
  EXPECT_EQ(s.triangles, 0u);
  EXPECT_NEAR(s.quad.scaled_jacobian.min, 1.0, 1e-15);
  EXPECT_NEAR(s.quad.max_angle_deg.max, 90.0, 1e-12);
  EXPECT_NEAR(s.quad.warp_deg.max, 0.0, 1e-12);
  EXPECT_EQ(s.quad.scaled_jacobian_histogram.counts.back(), 4u);
  EXPECT_EQ(s.triangle.min_angle_deg.count, 0u);
  EXPECT_EQ(s.far_field.edges, 12u);
  EXPECT_EQ(s.far_field.conforming, 12u);
  EXPECT_EQ(s.neighbour_pairs, 4u);
}

TEST(MeasureQuality, MetricsInBlocksOnThreadsGiveTheSameFigures) {
  // 81,608 triangles: past the first block of 65,536 elements.
  FaceMesh m = grid_triangles(0, 202, 202, [](int i) { return i + 0.25 * std::sin(0.7 * i); }, no_chamber);
  for (std::size_t v = 0; v < m.nodes.size(); ++v) m.nodes[v].y() += 0.2 * std::sin(1.3 * static_cast<double>(v));
  const auto target = [](const Vec3& p) { return 1.0 + 0.001 * p.x(); };
  const QualityStats alone = measure_quality(m, target, up);
  const QualityStats threaded = measure_quality(m, target, up, nullptr, testing::thread_per_item());
  EXPECT_EQ(alone.triangles, m.elements.size() / 3);
  EXPECT_GT(alone.triangle.min_angle_deg.max - alone.triangle.min_angle_deg.min, 5.0);
  EXPECT_EQ(to_json(alone).dump(), to_json(threaded).dump());
  // The boundary edges, kept for the seam checks, too.
  ASSERT_EQ(alone.seams.size(), 4u * 202);
  ASSERT_EQ(threaded.seams.size(), alone.seams.size());
  for (const auto& [edge, seam] : alone.seams) {
    const auto it = threaded.seams.find(edge);
    ASSERT_NE(it, threaded.seams.end());
    EXPECT_EQ(seam.ratio, it->second.ratio);
    EXPECT_EQ(seam.element_size, it->second.element_size);
  }
}

}  // namespace
}  // namespace bicameral
