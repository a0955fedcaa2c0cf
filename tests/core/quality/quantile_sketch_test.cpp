// Tests for core/quality/quantile_sketch.h.
#include "core/quality/quantile_sketch.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

TEST(QuantileSketch, NearestRankWithinHalfABin) {
  std::vector<double> v;
  for (int i = 1; i <= 1000; ++i) v.push_back(i * 0.09);  // 0.09 .. 90
  QuantileSketch s(QuantileSketch::Scale::kLinear, 0.1);
  s.add_all(v);
  EXPECT_EQ(s.count(), 1000u);
  // Rank ceil(0.01·1000) = 10 → 0.9; rank 990 → 89.1.
  EXPECT_NEAR(s.quantile(0.01), 0.9, 0.05 + 1e-12);
  EXPECT_NEAR(s.quantile(0.99), 89.1, 0.05 + 1e-12);
  EXPECT_NEAR(s.quantile(1.0), 90.0, 0.05 + 1e-12);
}

TEST(QuantileSketch, MergeEqualsAddingEverything) {
  std::vector<double> a, b, all;
  for (int i = 0; i < 500; ++i) a.push_back(30.0 + i * 0.01);
  for (int i = 0; i < 300; ++i) b.push_back(10.0 + i * 0.1);
  all = a;
  all.insert(all.end(), b.begin(), b.end());
  QuantileSketch sa(QuantileSketch::Scale::kLinear, 0.1), sb = sa, s_all = sa;
  sa.add_all(a);
  sb.add_all(b);
  s_all.add_all(all);
  sa.merge(sb);
  EXPECT_EQ(sa.count(), 800u);
  for (double p : {0.01, 0.25, 0.5, 0.99}) EXPECT_DOUBLE_EQ(sa.quantile(p), s_all.quantile(p));
}

TEST(QuantileSketch, LogScaleHasRelativeResolutionAndSkipsNonPositive) {
  QuantileSketch s(QuantileSketch::Scale::kLog, std::log(1.001));
  s.add_all({1.0, 2.0, 1e6, -3.0, 0.0, std::nan("")});
  EXPECT_EQ(s.count(), 3u);
  EXPECT_NEAR(s.quantile(1.0), 1e6, 1e6 * 0.0005);
  EXPECT_NEAR(s.quantile(0.01), 1.0, 0.0005);
}

TEST(QuantileSketch, WideSpreadFallsBackToSortingKeys) {
  QuantileSketch s(QuantileSketch::Scale::kLinear, 1e-9);
  s.add_all({0.0, 5.0, 5.0, 1e3});
  EXPECT_EQ(s.count(), 4u);
  EXPECT_NEAR(s.quantile(0.5), 5.0, 1e-9);
  EXPECT_NEAR(s.quantile(1.0), 1e3, 1e-6);
  EXPECT_TRUE(std::isnan(QuantileSketch().quantile(0.5)));
}

TEST(QuantileSketch, AddAllExactSelectsTheTrueOrderStatistics) {
  // Many values share a bin (width 1), with duplicates and skipped entries.
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) v.push_back(std::fmod(i * 0.737, 3.0));
  v.push_back(std::nan(""));
  std::vector<double> sorted = v;
  sorted.pop_back();
  std::sort(sorted.begin(), sorted.end());
  QuantileSketch s(QuantileSketch::Scale::kLinear, 1.0);
  const std::vector<double> q = s.add_all_exact(v, {0.01, 0.5, 0.99, 1.0});
  EXPECT_EQ(s.count(), 1000u);
  EXPECT_EQ(q[0], sorted[9]);    // rank 10
  EXPECT_EQ(q[1], sorted[499]);  // rank 500
  EXPECT_EQ(q[2], sorted[989]);  // rank 990
  EXPECT_EQ(q[3], sorted[999]);
  EXPECT_EQ(QuantileSketch::nearest_rank(0.01, 1), 1u);
  EXPECT_EQ(QuantileSketch::nearest_rank(0.99, 200), 198u);
}

}  // namespace
}  // namespace bicameral
