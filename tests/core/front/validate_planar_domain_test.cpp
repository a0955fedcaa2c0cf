// File: validate_planar_domain_test.cpp
// Every malformed domain is InvalidArgument, naming the loop and segment.
#include "core/front/validate_planar_domain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "core/geom/predicates.h"

namespace bicameral {
namespace {

PlanarDomain square(double s = 10) {
  PlanarDomain d;
  d.points = {{0, 0}, {s, 0}, {s, s}, {0, s}};
  d.loops = {{0, 1, 2, 3}};
  return d;
}

// Appends a clockwise square hole [x0, x1]^2.
void add_hole(PlanarDomain* d, double x0, double x1) {
  const int b = static_cast<int>(d->points.size());
  d->points.insert(d->points.end(), {{x0, x0}, {x0, x1}, {x1, x1}, {x1, x0}});
  d->loops.push_back({b, b + 1, b + 2, b + 3});
}

void expect_invalid(const PlanarDomain& d, const std::string& fragment) {
  const absl::Status st = validate_planar_domain(d);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument) << st;
  EXPECT_NE(st.message().find(fragment), std::string::npos) << "message: " << st.message();
}

TEST(ValidatePlanarDomain, AcceptsSquareWithHole) {
  PlanarDomain d = square();
  add_hole(&d, 3, 6);
  EXPECT_TRUE(validate_planar_domain(d).ok());
}

TEST(ValidatePlanarDomain, AcceptsUnusedInteriorPoints) {
  PlanarDomain d = square();
  d.points.push_back({5, 5});
  EXPECT_TRUE(validate_planar_domain(d).ok());
}

TEST(ValidatePlanarDomain, RejectsEmptyAndShortLoops) {
  PlanarDomain d;
  expect_invalid(d, "no loop");
  d = square();
  d.loops[0] = {0, 1};
  expect_invalid(d, "loop 0 has 2 points");
}

TEST(ValidatePlanarDomain, RejectsBadIndicesAndCoordinates) {
  PlanarDomain d = square();
  d.loops[0][2] = 7;
  expect_invalid(d, "loop 0 segment 2: point index 7 out of range");
  d = square();
  d.points[1].x() = std::nan("");
  expect_invalid(d, "point 1 has a non-finite coordinate");
  d = square();
  d.points[2].y() = 1e200;
  expect_invalid(d, "point 2 has a coordinate beyond 1e100");
}

TEST(ValidatePlanarDomain, RejectsRepeatedPoints) {
  PlanarDomain d = square();
  d.loops[0] = {0, 1, 2, 1, 3};
  expect_invalid(d, "loop 0 segment 3 repeats point 1");
  d = square();
  add_hole(&d, 3, 6);
  d.loops[1][2] = 2;  // the hole reuses a corner of the outer loop
  expect_invalid(d, "loop 1 segment 2 repeats point 2");
  d = square();
  d.points.push_back({10, 10});  // an interior point at the place of point 2
  expect_invalid(d, "points 2 and 4 coincide");
}

TEST(ValidatePlanarDomain, RejectsSelfIntersection) {
  PlanarDomain d = square();
  d.loops[0] = {0, 2, 1, 3};  // bow tie
  expect_invalid(d, "self-intersects");
  expect_invalid(d, "loop 0 segment 0");
}

TEST(ValidatePlanarDomain, RejectsBacktrackingSpike) {
  PlanarDomain d;
  d.points = {{0, 0}, {10, 0}, {10, 10}, {5, 5}, {7, 7}, {0, 10}};
  d.loops = {{0, 1, 2, 3, 4, 5}};  // 3 -> 4 runs back along 2 -> 3
  expect_invalid(d, "self-intersects");
}

TEST(ValidatePlanarDomain, RejectsLoopsThatCrossOrTouch) {
  PlanarDomain d = square();
  add_hole(&d, 8, 12);  // crosses the outer loop
  expect_invalid(d, "loop 0 segment ");
  expect_invalid(d, " intersects loop 1 segment ");
  d = square();
  const int b = static_cast<int>(d.points.size());
  d.points.insert(d.points.end(), {{5, 0}, {6, 2}, {4, 2}});  // a hole vertex on the outer boundary
  d.loops.push_back({b, b + 2, b + 1});
  expect_invalid(d, "intersects loop 1 segment");
}

TEST(ValidatePlanarDomain, RejectsWrongOrientation) {
  PlanarDomain d = square();
  d.loops[0] = {3, 2, 1, 0};
  expect_invalid(d, "loop 0 segment 3: the loop has the wrong orientation");
  d = square();
  add_hole(&d, 3, 6);
  d.loops[1] = {d.loops[1][3], d.loops[1][2], d.loops[1][1], d.loops[1][0]};
  expect_invalid(d, "loop 1 segment 3: the loop has the wrong orientation");
}

TEST(ValidatePlanarDomain, RejectsZeroAreaLoop) {
  PlanarDomain d;
  d.points = {{0, 0}, {1, 1}, {2, 2}};
  d.loops = {{0, 1, 2}};
  const absl::Status st = validate_planar_domain(d);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("loop 0 segment"), std::string::npos) << st.message();
}

// The O(n^2) definition the sweep must agree with: two segments of the
// loops share a point other than the common end of loop neighbours.
bool any_intersection(const PlanarDomain& d) {
  struct Seg {
    int loop, index;
    Vec2 a, b;
  };
  std::vector<Seg> segs;
  for (std::size_t l = 0; l < d.loops.size(); ++l)
    for (std::size_t k = 0; k < d.loops[l].size(); ++k)
      segs.push_back({static_cast<int>(l), static_cast<int>(k), d.points[d.loops[l][k]],
                      d.points[d.loops[l][(k + 1) % d.loops[l].size()]]});
  const auto in_box = [](const Vec2& a, const Vec2& b, const Vec2& q) {
    return std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= q.y() &&
           q.y() <= std::max(a.y(), b.y());
  };
  const auto on = [&](const Vec2& a, const Vec2& b, const Vec2& q) {
    return orient2d(a, b, q) == Orientation::kZero && in_box(a, b, q);
  };
  for (std::size_t i = 0; i < segs.size(); ++i)
    for (std::size_t j = i + 1; j < segs.size(); ++j) {
      const Seg& s = segs[i];
      const Seg& t = segs[j];
      const int n = static_cast<int>(d.loops[s.loop].size());
      if (s.loop == t.loop && (t.index == (s.index + 1) % n || s.index == (t.index + 1) % n)) {
        // Neighbours share one end; they meet elsewhere only when collinear and overlapping.
        const Seg& first = t.index == (s.index + 1) % n ? s : t;
        const Seg& second = t.index == (s.index + 1) % n ? t : s;
        if (on(first.a, first.b, second.b) || on(second.a, second.b, first.a)) return true;
        continue;
      }
      const Orientation o1 = orient2d(s.a, s.b, t.a), o2 = orient2d(s.a, s.b, t.b);
      const Orientation o3 = orient2d(t.a, t.b, s.a), o4 = orient2d(t.a, t.b, s.b);
      if (o1 != o2 && o3 != o4 && o1 != Orientation::kZero && o2 != Orientation::kZero &&
          o3 != Orientation::kZero && o4 != Orientation::kZero)
        return true;
      if (on(s.a, s.b, t.a) || on(s.a, s.b, t.b) || on(t.a, t.b, s.a) || on(t.a, t.b, s.b)) return true;
    }
  return false;
}

// Random loops on a 7 x 7 lattice (collinear runs, touches and overlaps are
// common there): the sweep finds an intersection exactly when there is one.
TEST(ValidatePlanarDomain, FindsAnIntersectionExactlyWhenTheBruteForceDoes) {
  std::mt19937 random(7);
  int with = 0, without = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    std::vector<int> cells(49);
    for (int i = 0; i < 49; ++i) cells[i] = i;
    std::shuffle(cells.begin(), cells.end(), random);
    PlanarDomain d;
    const int loops = 1 + static_cast<int>(random() % 3);
    int used = 0;
    for (int l = 0; l < loops; ++l) {
      const int n = 3 + static_cast<int>(random() % 6);
      std::vector<int> loop;
      for (int k = 0; k < n; ++k, ++used) {
        d.points.push_back({static_cast<double>(cells[used] % 7), static_cast<double>(cells[used] / 7)});
        loop.push_back(used);
      }
      d.loops.push_back(loop);
    }
    const bool expected = any_intersection(d);
    const absl::Status st = validate_planar_domain(d);
    const bool found = st.message().find("intersect") != std::string::npos;
    EXPECT_EQ(found, expected) << "trial " << trial << ": " << st;
    (expected ? with : without)++;
  }
  EXPECT_GT(with, 1000);
  EXPECT_GT(without, 200);
}

// The shape of issue 25 (a needle a million long and a few units wide, a
// segment every 8 units on both sides: 131,072 segments). A grid clamped to
// 2048 cells a side held 64 segments per cell; the sweep keeps a handful
// on its line. A cancelled token stops it at once.
TEST(ValidatePlanarDomain, ANeedleOfAQuarterMillionSegmentsIsCheckedAndCanBeCancelled) {
  PlanarDomain d;
  const int n = 65536;
  std::vector<int> loop;
  for (int i = 0; i <= n; ++i) {  // bottom side, out to the tip
    d.points.push_back({120.0 + 8.0 * i, 68.0 + 4.0 * i / n});
    loop.push_back(i);
  }
  for (int i = n - 1; i >= 0; --i) {  // top side, back
    d.points.push_back({120.0 + 8.0 * i, 76.0 - 4.0 * i / n});
    loop.push_back(static_cast<int>(d.points.size()) - 1);
  }
  d.loops = {loop};
  EXPECT_TRUE(validate_planar_domain(d).ok());
  CancelToken cancelled;
  cancelled.cancel();
  EXPECT_EQ(validate_planar_domain(d, &cancelled).code(), absl::StatusCode::kCancelled);
}

}  // namespace
}  // namespace bicameral
