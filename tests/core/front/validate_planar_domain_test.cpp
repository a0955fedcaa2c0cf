// File: validate_planar_domain_test.cpp
// Every malformed domain is InvalidArgument, naming the loop and segment.
#include "core/front/validate_planar_domain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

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
  expect_invalid(d, "loop 0 segment 1 intersects loop 1 segment");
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

}  // namespace
}  // namespace bicameral
