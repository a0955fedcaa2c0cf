// chart_around: the patch of a face about a point, flattened on its own.
// On a full cylinder, whose face chart is an annulus scaled by e^(z/r), the
// patch unrolls isometrically: chart distances are geodesic distances.
#include "core/flatten/local_chart.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/flatten/face_chart.h"
#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

Vec3 on_cylinder(double r, double angle, double z) { return Vec3(r * std::cos(angle), r * std::sin(angle), z); }

TEST(LocalChart, CylinderPatchIsUnrolledIsometrically) {
  const double r = 10, h = 12;
  const Surface cylinder = test::cylinder(r, h, 0.3);
  const TopoFace face = test::whole_face(cylinder);
  auto face_chart = chart_face(cylinder, face);
  ASSERT_TRUE(face_chart.ok()) << face_chart.status();
  const Vec3 centre = on_cylinder(r, 0.5, 6);
  auto own = chart_around(cylinder, face, centre, 5);
  ASSERT_TRUE(own.ok()) << own.status();
  const Vec2 c = (*own)->to_2d(centre);
  double worst = 0, worst_face = 0;
  for (double angle : {0.1, 0.3, 0.6, 0.8, 0.9})
    for (double z : {2.5, 4.0, 6.0, 8.0, 9.5}) {
      const Vec3 p = on_cylinder(r, angle, z);
      const double geodesic = std::hypot(r * (angle - 0.5), z - 6);
      if (geodesic > 4.5) continue;
      worst = std::max(worst, std::abs(((*own)->to_2d(p) - c).norm() - geodesic) / geodesic);
      // The face chart, scaled at the centre: off by e^(Δz/r), up to 1.5x here.
      const double k = (*face_chart)->stretch_at((*face_chart)->to_2d(centre));
      worst_face = std::max(worst_face, std::abs(k * ((*face_chart)->to_2d(p) - (*face_chart)->to_2d(centre)).norm() -
                                                 geodesic) / geodesic);
    }
  std::printf("[local chart] relative error of chart distances against geodesics: own %.4f, face %.4f\n", worst,
              worst_face);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(worst_face, 0.1);  // what the own chart is for
  EXPECT_NEAR((*own)->stretch_at(c), 1.0, 0.01);
  // Round trip on the surface.
  const Vec3 p = on_cylinder(r, 0.7, 7);
  EXPECT_LT(((*own)->to_3d((*own)->to_2d(p)) - p).norm(), 0.01);
}

TEST(LocalChart, ARadiusBeyondTheFaceTakesTheWholeFace) {
  // The patch is then the whole annulus, which flattens like the face: a
  // point on the far side maps back onto itself.
  const Surface cylinder = test::cylinder(5, 6, 0.5);
  auto own = chart_around(cylinder, test::whole_face(cylinder), on_cylinder(5, 0, 3), 100);
  ASSERT_TRUE(own.ok()) << own.status();
  const Vec3 far = on_cylinder(5, M_PI, 1);
  EXPECT_LT(((*own)->to_3d((*own)->to_2d(far)) - far).norm(), 0.05);
}

TEST(LocalChart, APointFarFromTheFaceIsFailedPrecondition) {
  const Surface cylinder = test::cylinder(5, 6, 0.5);
  auto own = chart_around(cylinder, test::whole_face(cylinder), Vec3(100, 0, 0), 2);
  EXPECT_EQ(own.status().code(), absl::StatusCode::kFailedPrecondition) << own.status();
  EXPECT_NE(own.status().message().find("face 1"), std::string::npos) << own.status();
}

}  // namespace
}  // namespace bicameral
