// Tests for core/quality/quality_json.h.
#include "core/quality/quality_json.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/quality/measure_quality.h"
#include "quality_test_meshes.h"

namespace bicameral {
namespace {

TEST(ToJson, HasTheDocumentedKeys) {
  const FaceMesh m = testing::grid_triangles(0, 2, 1, testing::unit_spacing, [](int i) { return i == 0; });
  const nlohmann::json j = to_json(measure_quality(m, [](const Vec3&) { return 1.0; }, testing::up));
  for (const char* key : {"elements", "triangles", "quads", "inverted", "degenerate", "percentiles", "triangle",
                          "quad", "size_conformity", "neighbour_size_ratio"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["elements"], 4);
  EXPECT_EQ(j["percentiles"], "exact");
  for (const char* key : {"min_angle_deg", "max_angle_deg", "gamma", "aspect_ratio"}) {
    const auto& s = j["triangle"][key];
    for (const char* f : {"count", "min", "p1", "mean", "p99", "max"}) EXPECT_TRUE(s.contains(f)) << key << f;
    EXPECT_EQ(s["count"], 4);
  }
  EXPECT_NEAR(j["triangle"]["min_angle_deg"]["min"].get<double>(), 45.0, 1e-12);
  const auto& h = j["triangle"]["min_angle_histogram"];
  EXPECT_EQ(h["counts"].size(), 18u);
  EXPECT_EQ(h["lo"], 0.0);
  EXPECT_EQ(h["hi"], 90.0);
  EXPECT_EQ(h["bin_width"], 5.0);
  // All four minimum angles are 45°, whichever side of the bin edge 45 the
  // rounding puts them.
  const Histogram layout(0.0, 90.0, 18);
  EXPECT_EQ(h["counts"][layout.bin_of(j["triangle"]["min_angle_deg"]["min"].get<double>())], 4);
  EXPECT_EQ(j["triangle"]["gamma_histogram"]["counts"].size(), 20u);
  // No quads: counts are 0 and values null, the keys are still there.
  for (const char* key : {"scaled_jacobian", "min_angle_deg", "max_angle_deg", "skew_deg", "warp_deg"}) {
    EXPECT_EQ(j["quad"][key]["count"], 0) << key;
    EXPECT_TRUE(j["quad"][key]["p1"].is_null()) << key;
  }
  EXPECT_EQ(j["quad"]["scaled_jacobian_histogram"]["counts"].size(), 40u);
  const auto& c = j["size_conformity"];
  EXPECT_NEAR(c["low"].get<double>(), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(c["high"].get<double>(), std::sqrt(2.0), 1e-15);
  for (const char* zone : {"chamber", "far_field"}) {
    for (const char* f : {"edges", "conforming", "share", "mean_ratio", "min_ratio", "max_ratio"}) {
      EXPECT_TRUE(c[zone].contains(f)) << zone << f;
    }
  }
  // 2 × 1 cells: 9 edges, the 5 touching column 0 (incl. x = 1) in the chamber.
  EXPECT_EQ(c["chamber"]["edges"], 5);
  EXPECT_EQ(c["far_field"]["edges"], 4);
  EXPECT_EQ(c["unsized_edges"], 0);
  EXPECT_EQ(j["neighbour_size_ratio"]["pairs"], 3);
  EXPECT_NEAR(j["neighbour_size_ratio"]["max"].get<double>(), 1.0, 1e-15);
}

TEST(ToJson, EmptyStatsGiveNulls) {
  const nlohmann::json j = to_json(QualityStats{});
  EXPECT_EQ(j["elements"], 0);
  EXPECT_TRUE(j["triangle"]["gamma"]["mean"].is_null());
  EXPECT_TRUE(j["size_conformity"]["chamber"]["share"].is_null());
  EXPECT_TRUE(j["neighbour_size_ratio"]["max"].is_null());
}

}  // namespace
}  // namespace bicameral
