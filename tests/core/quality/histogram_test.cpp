// Tests for core/quality/histogram.h.
#include "core/quality/histogram.h"

#include <cmath>

#include <gtest/gtest.h>

namespace bicameral {
namespace {

TEST(Histogram, BinsAreHalfOpenAndTheLastIsClosed) {
  Histogram h(0.0, 1.0, 20);
  EXPECT_DOUBLE_EQ(h.bin_width(), 0.05);
  h.add(0.0);
  h.add(0.049);
  h.add(0.5);
  h.add(1.0);  // the ideal value lands in the last bin
  EXPECT_EQ(h.counts[0], 2u);
  EXPECT_EQ(h.counts[10], 1u);
  EXPECT_EQ(h.counts[19], 1u);
  EXPECT_EQ(h.total(), 4u);
}

TEST(Histogram, OutOfRangeClampsAndNanIsIgnored) {
  Histogram h(-1.0, 1.0, 40);
  h.add(-7.0);
  h.add(1e300);
  h.add(std::nan(""));
  EXPECT_EQ(h.counts.front(), 1u);
  EXPECT_EQ(h.counts.back(), 1u);
  EXPECT_EQ(h.total(), 2u);
}

TEST(Histogram, MergeSameLayoutAddsBins) {
  Histogram a(0.0, 90.0, 18), b(0.0, 90.0, 18);
  a.add(12.0);
  b.add(13.0);
  b.add(80.0);
  a.merge(b);
  EXPECT_EQ(a.counts[2], 2u);
  EXPECT_EQ(a.counts[16], 1u);
  EXPECT_EQ(a.total(), 3u);
}

TEST(Histogram, MergeIntoEmptyCopiesAndOtherLayoutKeepsCounts) {
  Histogram empty;
  Histogram b(0.0, 1.0, 10);
  b.add(0.55);
  empty.merge(b);
  EXPECT_EQ(empty.counts.size(), 10u);
  EXPECT_EQ(empty.counts[5], 1u);

  Histogram coarse(0.0, 1.0, 2);
  coarse.merge(b);  // bin [0.5, 0.6) re-counted at 0.55
  EXPECT_EQ(coarse.counts[1], 1u);
  EXPECT_EQ(coarse.total(), 1u);
}

}  // namespace
}  // namespace bicameral
