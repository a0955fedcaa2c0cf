// Layer radii of the thickness functions (chamber_layers.h).
#include "core/sizing/chamber_layers.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

LayerRequest chamber(LayerFunction f, double radius, double size, int count = 0) {
  LayerRequest c;
  c.radius = radius;
  c.size = size;
  c.function = f;
  c.count = count;
  return c;
}

TEST(ChamberLayers, FibonacciIsThePapersEquationEight) {
  // Total thickness 2L = 20 in 6 layers: radii 0.5, 1, 2, 3.5, 6, 10.
  auto layers = chamber_layers(chamber(LayerFunction::kFibonacci, 10, 0.5, 6));
  ASSERT_TRUE(layers.ok()) << layers.status();
  const std::vector<double> expected{0.5, 1, 2, 3.5, 6, 10};
  ASSERT_EQ(layers->radii.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_NEAR(layers->radii[k], expected[k], 1e-12);
}

TEST(ChamberLayers, FibonacciCountDefaultsToTheFirstLayerClosestToTheLocalSize) {
  auto layers = chamber_layers(chamber(LayerFunction::kFibonacci, 10, 0.5));
  ASSERT_TRUE(layers.ok());
  EXPECT_EQ(layers->radii.size(), 6u);
}

TEST(ChamberLayers, ConstantFillsTheRadiusEvenly) {
  auto layers = chamber_layers(chamber(LayerFunction::kConstant, 5, 0.5));
  ASSERT_TRUE(layers.ok());
  ASSERT_EQ(layers->radii.size(), 10u);
  for (std::size_t k = 0; k < 10; ++k) EXPECT_NEAR(layers->radii[k], 0.5 * (k + 1), 1e-12);
}

TEST(ChamberLayers, ShapedFunctionsGrowMonotonicallyAndEndAtR) {
  for (LayerFunction f : {LayerFunction::kRamp, LayerFunction::kSinusoidal, LayerFunction::kParabolic}) {
    auto layers = chamber_layers(chamber(f, 10, 0.5));
    ASSERT_TRUE(layers.ok());
    EXPECT_NEAR(layers->radii.back(), 10, 1e-12);
    double previous = 0, thickness = 0;
    for (double r : layers->radii) {
      EXPECT_GE(r - previous, thickness - 1e-12);  // never thinner than the layer before
      thickness = r - previous;
      previous = r;
    }
    EXPECT_GT(layers->radii.size(), 2u);
  }
}

TEST(ChamberLayers, ExplicitRadiiAreKeptAndCheckedAgainstR) {
  LayerRequest c = chamber(LayerFunction::kExplicit, 5, 0.5);
  c.radii = {1, 2.5, 5};
  auto layers = chamber_layers(c);
  ASSERT_TRUE(layers.ok());
  EXPECT_EQ(layers->radii, c.radii);
  c.radii = {1, 0.5};
  EXPECT_EQ(chamber_layers(c).status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(ChamberLayers, LinearSizeFunctionThickensTheLayers) {
  LayerRequest c = chamber(LayerFunction::kConstant, 10, 0.5);
  c.end_size = 1.5;
  auto layers = chamber_layers(c);
  ASSERT_TRUE(layers.ok());
  const auto& r = layers->radii;
  ASSERT_GT(r.size(), 3u);
  EXPECT_NEAR(r.back(), 10, 1e-12);
  EXPECT_LT(r[0], 0.7);
  EXPECT_GT(r.back() - r[r.size() - 2], 1.0);
}

TEST(ChamberLayers, RowsPlanSplitsTwoThickLayersButNeverEvenOnes) {
  // constant:3 has radius ratios 2 and 1.5, but even layers are a
  // lattice's rows: split into circles of one node count, their boundary
  // fronts stopped matching the lattice the chamber lays (an edge point's
  // chamber was 90 % near-ideal, a corner's 69 %, worst 26.6 degrees).
  auto even = chamber_layers(chamber(LayerFunction::kConstant, 6, 0.5, 3));
  ASSERT_TRUE(even.ok());
  EXPECT_FALSE(polar_rows_plan(*even));
  EXPECT_FALSE(staggered_fronts(*even));
  const ChamberFronts fronts = chamber_fronts(*even, false);
  ASSERT_EQ(fronts.radii.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(fronts.radii[k], 2.0 * (k + 1), 1e-12);
  // A ramp of s_l 1 over R 4 is two layers 1 and 3 thick: one row each was
  // a chamber of two triangles at an edge point. Split, the second layer
  // is rows of ratio <= kMaxRowRatio.
  auto two = chamber_layers(chamber(LayerFunction::kRamp, 4, 1));
  ASSERT_TRUE(two.ok());
  ASSERT_EQ(two->radii.size(), 2u);
  const auto plan = polar_rows_plan(*two);
  ASSERT_TRUE(plan);
  ASSERT_GE(plan->rows.size(), 2u);
  double previous = two->radii[0];
  for (double r : plan->rows) {
    EXPECT_LE(r / previous, kMaxRowRatio + 1e-12);
    previous = r;
  }
  EXPECT_DOUBLE_EQ(plan->rows.back(), 4);
  // One layer stays one.
  LayerRequest single = chamber(LayerFunction::kExplicit, 4, 1);
  single.radii = {4};
  auto one = chamber_layers(single);
  ASSERT_TRUE(one.ok());
  EXPECT_FALSE(polar_rows_plan(*one));
}

TEST(ChamberLayers, HugeLayerCountsAreRefused) {
  EXPECT_EQ(chamber_layers(chamber(LayerFunction::kConstant, 1e9, 1e-3)).status().code(),
            absl::StatusCode::kResourceExhausted);
}

}  // namespace
}  // namespace bicameral
