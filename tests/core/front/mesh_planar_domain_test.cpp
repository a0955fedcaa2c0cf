// File: mesh_planar_domain_test.cpp
// The front mesher end to end: validity on every sample domain, the quality
// targets (min angle, size conformity) and the error contract.
#include "core/front/mesh_planar_domain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

using testing::check_mesh;
using testing::measure;
using testing::Quality;

struct Targets {
  double worst = 35, p1 = 40, mean = 54, conformity = 0.95, conformity_interior = 0.99;
};

Quality mesh_and_check(const char* name, const PlanarDomain& d, const SizeField2& h, const Targets& want) {
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{});
  EXPECT_TRUE(m.ok()) << m.status();
  if (!m.ok()) return {};
  EXPECT_EQ(check_mesh(*m, d), "") << name;
  const Quality q = measure(*m, d, h);
  std::printf("[ figures  ] %-16s %7zu triangles  min angle %.2f  p1 %.2f  mean %.2f  conformity %.4f (interior %.4f)\n",
              name, q.triangles, q.worst_min_angle, q.p1_min_angle, q.mean_min_angle, q.conformity,
              q.conformity_interior);
  EXPECT_GE(q.worst_min_angle, want.worst) << name;
  EXPECT_GE(q.p1_min_angle, want.p1) << name;
  EXPECT_GE(q.mean_min_angle, want.mean) << name;
  EXPECT_GE(q.conformity, want.conformity) << name;
  EXPECT_GE(q.conformity_interior, want.conformity_interior) << name;
  return q;
}

TEST(MeshPlanarDomain, UniformSquareCoarse) {
  UniformSizeField2 h(8.0);
  mesh_and_check("square h=8", testing::square_domain(100, h), h, {});
}

TEST(MeshPlanarDomain, UniformSquareMedium) {
  UniformSizeField2 h(2.0);
  const Quality q = mesh_and_check("square h=2", testing::square_domain(100, h), h, {});
  // About area / (sqrt(3)/4 h^2) triangles.
  EXPECT_NEAR(q.triangles, 10000 / (std::sqrt(3.0) / 4 * 4), 0.1 * 10000 / (std::sqrt(3.0) / 4 * 4));
}

TEST(MeshPlanarDomain, UniformSquareFine) {
  UniformSizeField2 h(0.5);
  mesh_and_check("square h=0.5", testing::square_domain(100, h), h, {});
}

TEST(MeshPlanarDomain, GradedSquare) {
  testing::CornerGradedSizeField h({0, 0}, 0.5, std::log(1.4), 8.0);
  mesh_and_check("square graded", testing::square_domain(100, h), h, {});
}

TEST(MeshPlanarDomain, SquareWithHole) {
  UniformSizeField2 h(2.0);
  mesh_and_check("square hole", testing::square_with_hole(100, 20, h), h, {});
}

TEST(MeshPlanarDomain, LShapeReentrantCorner) {
  UniformSizeField2 h(2.0);
  mesh_and_check("L-shape", testing::l_shape(100, h), h, {});
}

TEST(MeshPlanarDomain, SharpCornerKeepsTheCornerAngle) {
  UniformSizeField2 h(2.0);
  Targets t;
  t.worst = 29.99;  // the input corner itself is 30 degrees
  mesh_and_check("wedge 30", testing::wedge(100, 30, h), h, t);
}

TEST(MeshPlanarDomain, BoundaryIsNeverSplitAndPointsKeepTheirOrder) {
  UniformSizeField2 h(3.0);
  const PlanarDomain d = testing::square_with_hole(60, 10, h);
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{});
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(check_mesh(*m, d), "");
  // No new point on the boundary: a new point is strictly inside the square
  // and strictly outside the hole.
  for (std::size_t i = d.points.size(); i < m->points.size(); ++i) {
    const Vec2& p = m->points[i];
    EXPECT_TRUE(p.x() > 0 && p.x() < 60 && p.y() > 0 && p.y() < 60);
    EXPECT_GT((p - Vec2(30, 30)).norm(), 10 * std::cos(testing::kPi / 19));
  }
}

TEST(MeshPlanarDomain, InteriorPointIsKeptFixed) {
  UniformSizeField2 h(4.0);
  PlanarDomain d = testing::square_domain(40, h);
  d.points.push_back({13.3, 21.7});
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{});
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(check_mesh(*m, d), "");
  const int v = static_cast<int>(d.points.size()) - 1;
  int uses = 0;
  for (const auto& t : m->triangles) uses += (t[0] == v) + (t[1] == v) + (t[2] == v);
  EXPECT_GE(uses, 3);
}

TEST(MeshPlanarDomain, IsDeterministic) {
  UniformSizeField2 h(2.5);
  const PlanarDomain d = testing::l_shape(50, h);
  const absl::StatusOr<TriMesh2> a = mesh_planar_domain(d, h, FrontOptions{});
  const absl::StatusOr<TriMesh2> b = mesh_planar_domain(d, h, FrontOptions{});
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a->points, b->points);
  EXPECT_EQ(a->triangles, b->triangles);
}

TEST(MeshPlanarDomain, SmoothingOffStillValid) {
  UniformSizeField2 h(2.0);
  const PlanarDomain d = testing::square_with_hole(50, 10, h);
  FrontOptions opt;
  opt.smoothing_passes = 0;
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, opt);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(check_mesh(*m, d), "");
}

TEST(MeshPlanarDomain, InvalidDomainNamesLoopAndSegment) {
  UniformSizeField2 h(1.0);
  PlanarDomain d;
  d.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  d.loops = {{0, 2, 1, 3}};
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{});
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(m.status().message().find("loop 0 segment"), std::string::npos) << m.status();
}

TEST(MeshPlanarDomain, TooManyPointsIsResourceExhausted) {
  UniformSizeField2 h(0.5);
  FrontOptions opt;
  opt.max_points = 5000;
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(testing::square_domain(100, h), h, opt);
  EXPECT_EQ(m.status().code(), absl::StatusCode::kResourceExhausted);
}

TEST(MeshPlanarDomain, CancelledTokenStopsTheMesher) {
  UniformSizeField2 h(0.5);
  CancelToken token;
  token.cancel();
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(testing::square_domain(100, h), h, FrontOptions{}, &token);
  EXPECT_EQ(m.status().code(), absl::StatusCode::kCancelled);
  CancelToken late(CancelToken::Clock::now() - std::chrono::seconds(1));
  const absl::StatusOr<TriMesh2> n = mesh_planar_domain(testing::square_domain(100, h), h, FrontOptions{}, &late);
  EXPECT_EQ(n.status().code(), absl::StatusCode::kDeadlineExceeded);
}

class BrokenSizeField final : public SizeField2 {
 public:
  double size_at(const Vec2& p) const override { return p.x() > 50 ? 0.0 : 2.0; }
};

TEST(MeshPlanarDomain, NonPositiveSizeIsInvalidArgument) {
  BrokenSizeField h;
  UniformSizeField2 boundary(2.0);
  const absl::StatusOr<TriMesh2> m = mesh_planar_domain(testing::square_domain(100, boundary), h, FrontOptions{});
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(m.status().message().find("size field"), std::string::npos) << m.status();
}

TEST(MeshPlanarDomain, BadSmoothingPassesIsInvalidArgument) {
  UniformSizeField2 h(2.0);
  FrontOptions opt;
  opt.smoothing_passes = -1;
  EXPECT_EQ(mesh_planar_domain(testing::square_domain(10, h), h, opt).status().code(),
            absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace bicameral
