// Tests for combining several controls' size laws at one point.
#include "core/sizing/combined_size.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

EdgeSizeLaw make(double s0, double r, double sg) {
  EdgeSizeLawParams p;
  p.local_size = s0;
  p.radius = r;
  p.global_size = sg;
  return *EdgeSizeLaw::create(p);
}

TEST(CombinedSize, SingleLawIsTheLaw) {
  const EdgeSizeLaw a = make(0.5, 5, 8);
  for (double d : {0.0, 3.0, 10.0, 20.0, 50.0}) EXPECT_DOUBLE_EQ(combined_size({&a}, {d}, 8), a.size_at(d));
}

TEST(CombinedSize, FinerRefiningLawWins) {
  const EdgeSizeLaw a = make(0.5, 5, 8);
  const EdgeSizeLaw b = make(1.0, 2, 8);
  for (double da : {0.0, 6.0, 14.0, 30.0}) {
    for (double db : {0.0, 3.0, 9.0, 40.0}) {
      EXPECT_DOUBLE_EQ(combined_size({&a, &b}, {da, db}, 8), std::min(a.size_at(da), b.size_at(db)));
    }
  }
}

TEST(CombinedSize, ReverseZoneHonouredOnlyWhereNoRefinementIsActive) {
  const EdgeSizeLaw fine = make(0.5, 5, 2);     // refining, reaches s_g at 15 + 1/ln1.4
  const EdgeSizeLaw coarse = make(8, 20, 2);    // reverse, back at s_g at 60
  // Inside both: refinement wins.
  EXPECT_DOUBLE_EQ(combined_size({&fine, &coarse}, {1.0, 10.0}, 2), 0.5);
  // Refining law already at s_g, reverse zone active: the coarse size.
  EXPECT_DOUBLE_EQ(combined_size({&fine, &coarse}, {40.0, 10.0}, 2), 8.0);
  EXPECT_GT(combined_size({&fine, &coarse}, {40.0, 30.0}, 2), 2.0);
  // Far from both: s_g.
  EXPECT_DOUBLE_EQ(combined_size({&fine, &coarse}, {100.0, 100.0}, 2), 2.0);
}

TEST(CombinedSize, OverlappingReverseZonesTakeTheCoarser) {
  const EdgeSizeLaw a = make(8, 20, 2);
  const EdgeSizeLaw b = make(5, 10, 2);
  EXPECT_DOUBLE_EQ(combined_size({&a, &b}, {45.0, 5.0}, 2), std::max(a.size_at(45), 5.0));
  // Continuous while b's zone fades out inside a's tail (a min over only
  // the active laws would jump from a's value up to b's here).
  double prev = combined_size({&a, &b}, {58.0, 20.0}, 2);
  for (double db = 20.0; db < 35.0; db += 1e-3) {
    const double h = combined_size({&a, &b}, {58.0, db}, 2);
    EXPECT_NEAR(h, prev, 1e-2) << db;
    EXPECT_GE(h, a.size_at(58.0));
    prev = h;
  }
}

TEST(CombinedSize, EmptyAndNullAreGlobal) {
  EXPECT_DOUBLE_EQ(combined_size({}, {}, 3.0), 3.0);
  EXPECT_DOUBLE_EQ(combined_size({nullptr}, {0.0}, 3.0), 3.0);
  const EdgeSizeLaw a = make(0.5, 5, 3);
  // Mismatched lengths: only the common prefix counts.
  EXPECT_DOUBLE_EQ(combined_size({&a, &a}, {0.0}, 3.0), 0.5);
}

}  // namespace
}  // namespace bicameral
