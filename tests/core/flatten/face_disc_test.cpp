// make_face_disc: the loops of a face, which one stays open, and the fans
// that close the others.
#include "core/flatten/face_disc.h"

#include <gtest/gtest.h>

#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

TEST(FaceDisc, CapIsADiscWithoutFans) {
  const Surface s = test::sphere_zone(10, M_PI / 3, 1.0);
  auto d = make_face_disc(s, test::whole_face(s, 3));
  ASSERT_TRUE(d.ok()) << d.status();
  EXPECT_EQ(d->face_id, 3);
  EXPECT_EQ(d->real_nodes, s.nodes.size());
  EXPECT_EQ(d->points.size(), s.nodes.size());
  EXPECT_EQ(d->real_triangles, s.triangles.size());
  EXPECT_TRUE(d->holes.empty());
  EXPECT_EQ(d->outer_loop.size(), static_cast<std::size_t>(test::ring_count(2 * M_PI * 10 * std::sin(M_PI / 3), 1.0)));
}

TEST(FaceDisc, CylinderKeepsOneRimOpenAndFillsTheOther) {
  const Surface s = test::cylinder(5, 4, 0.8);
  auto d = make_face_disc(s, test::whole_face(s, 3));
  ASSERT_TRUE(d.ok()) << d.status();
  ASSERT_EQ(d->holes.size(), 1u);
  const std::size_t rim = d->outer_loop.size();
  EXPECT_EQ(d->holes[0].size(), rim);
  EXPECT_EQ(d->points.size(), d->real_nodes + 1);               // one virtual centre
  EXPECT_EQ(d->triangles.size(), d->real_triangles + rim);      // its fan
  const Vec3& centre = d->points.back();
  EXPECT_NEAR(Vec3(centre.x(), centre.y(), 0).norm(), 0.0, 1e-9);  // on the axis
  // Fan triangles run against the rim, like the face's own triangles.
  const auto& hole = d->holes[0];
  EXPECT_EQ(d->triangles[d->real_triangles][0], hole[1]);
  EXPECT_EQ(d->triangles[d->real_triangles][1], hole[0]);
}

TEST(FaceDisc, OuterLoopIsTheLongest) {
  const Surface s = test::sphere_zone(10, 2.0, 1.0, 0.5);  // a zone: rims of radius 10 sin 0.5 and 10 sin 2
  auto d = make_face_disc(s, test::whole_face(s, 3));
  ASSERT_TRUE(d.ok()) << d.status();
  ASSERT_EQ(d->holes.size(), 1u);
  EXPECT_GT(d->outer_loop.size(), d->holes[0].size());
}

}  // namespace
}  // namespace bicameral
