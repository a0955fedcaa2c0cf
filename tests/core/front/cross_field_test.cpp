// File: cross_field_test.cpp
// The cross field of a domain (nearest loop segment, folded into [0°, 90°))
// against a brute-force search, and the right-angled front it steers:
// aligned and rotated squares come out as right isosceles triangles.
#include "core/front/cross_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/front/mesh_planar_domain.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

using testing::kPi;

double axis_angle_deg(const Vec2& axis) { return std::atan2(axis.y(), axis.x()) * 180 / kPi; }

// The folded direction of the nearest segment, by looking at every segment.
double brute_force_angle_deg(const PlanarDomain& d, const Vec2& p, double* distance) {
  double best = INFINITY, angle = 0;
  for (const auto& loop : d.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2 a = d.points[loop[i]], b = d.points[loop[(i + 1) % loop.size()]];
      const Vec2 ab = b - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double dist = (p - (a + t * ab)).norm();
      if (dist < best) {
        best = dist;
        angle = std::fmod(std::atan2(ab.y(), ab.x()) * 180 / kPi + 360.0, 90.0);
      }
    }
  }
  *distance = best;
  return angle;
}

std::vector<Vec2> rotated_square(double side, double degrees, Vec2 centre) {
  const double c = std::cos(degrees * kPi / 180), s = std::sin(degrees * kPi / 180);
  std::vector<Vec2> out;
  for (const Vec2& q : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)})
    out.push_back(centre + 0.5 * side * Vec2(c * q.x() - s * q.y(), s * q.x() + c * q.y()));
  return out;
}

TEST(CrossField, EmptyDomainIsAxisAligned) {
  const CrossField2 cross{PlanarDomain{}};
  EXPECT_EQ(cross.axis_at(Vec2(3, 4)), Vec2(1, 0));
}

TEST(CrossField, RotatedSquareHasItsSidesCrossEverywhere) {
  PlanarDomain d;
  testing::add_polygon_loop(&d, rotated_square(50, 30, Vec2(10, -5)), UniformSizeField2(2.5));
  const CrossField2 cross(d);
  for (const Vec2& p : {Vec2(10, -5), Vec2(20, 0), Vec2(-5, -10), Vec2(25, 10)}) {
    const Vec2 axis = cross.axis_at(p);
    EXPECT_NEAR(axis.norm(), 1.0, 1e-12);
    EXPECT_NEAR(axis_angle_deg(axis), 30.0, 1e-9) << p.transpose();
  }
}

// Holes and a star-shaped outer loop: the grid search finds the nearest
// segment (or one as near: ties fold to either cross).
TEST(CrossField, MatchesTheNearestSegmentOfABruteForceSearch) {
  PlanarDomain d;
  std::vector<Vec2> star;
  for (int k = 0; k < 14; ++k) {
    const double r = k % 2 == 0 ? 60 : 35, a = 2 * kPi * k / 14;
    star.push_back(Vec2(r * std::cos(a), r * std::sin(a)));
  }
  testing::add_polygon_loop(&d, star, UniformSizeField2(3));
  std::vector<Vec2> hole;
  for (int k = 0; k < 40; ++k) hole.push_back(Vec2(8 + 10 * std::cos(-2 * kPi * k / 40), 3 + 10 * std::sin(-2 * kPi * k / 40)));
  testing::add_polygon_loop(&d, hole, UniformSizeField2(3));
  const CrossField2 cross(d);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-70, 70);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(u(rng), u(rng));
    double nearest;
    const double expected = brute_force_angle_deg(d, p, &nearest);
    const double got = axis_angle_deg(cross.axis_at(p));
    double gap = std::fabs(got - expected);
    gap = std::min(gap, 90 - gap);
    if (gap > 1e-9) {
      // A tie: another segment at the same distance has that cross.
      double tied = INFINITY;
      for (const auto& loop : d.loops)
        for (std::size_t k = 0; k < loop.size(); ++k) {
          const Vec2 a = d.points[loop[k]], b = d.points[loop[(k + 1) % loop.size()]];
          const double ang = std::fmod(std::atan2((b - a).y(), (b - a).x()) * 180 / kPi + 360.0, 90.0);
          double g = std::fabs(ang - got);
          if (std::min(g, 90 - g) > 1e-9) continue;
          const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
          tied = std::min(tied, (p - (a + t * (b - a))).norm());
        }
      EXPECT_NEAR(tied, nearest, 1e-9) << "at " << p.transpose() << ": " << got << " vs " << expected;
    }
  }
}

// The share of triangles whose angles are 45/45/90 within 1°.
double right_isosceles_share(const TriMesh2& m) {
  int right = 0;
  for (const auto& t : m.triangles) {
    const Vec2 &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
    const double lo = testing::min_angle_deg(a, b, c);
    const double ab = (b - a).norm(), bc = (c - b).norm(), ca = (a - c).norm();
    const double longest = std::max({ab, bc, ca});
    const double hi = std::acos(std::clamp((ab * ab + bc * bc + ca * ca - 2 * longest * longest) /
                                               (2 * (ab * bc * ca / longest)), -1.0, 1.0)) * 180 / kPi;
    right += lo > 44 && std::fabs(hi - 90) < 1;
  }
  return static_cast<double>(right) / m.triangles.size();
}

TEST(RightAngledFront, AlignedAndRotatedSquaresComeOutAsRightIsoscelesTriangles) {
  for (double degrees : {0.0, 30.0, 73.0}) {
    PlanarDomain d;
    testing::add_polygon_loop(&d, rotated_square(60, degrees, Vec2(0, 0)), UniformSizeField2(3));
    FrontOptions options;
    options.right_angled = true;
    const auto m = mesh_planar_domain(d, UniformSizeField2(3), options);
    ASSERT_TRUE(m.ok()) << m.status();
    EXPECT_EQ(testing::check_mesh(*m, d), "");
    const double share = right_isosceles_share(*m);
    std::printf("[right-angled] square at %4.1f deg: %zu triangles, %.1f%% right isosceles\n", degrees,
                m->triangles.size(), 100 * share);
    EXPECT_GT(share, 0.98) << degrees;
    // 20 x 20 squares of side 3, two triangles each.
    EXPECT_NEAR(static_cast<double>(m->triangles.size()), 800, 8) << degrees;
  }
}

}  // namespace
}  // namespace bicameral
