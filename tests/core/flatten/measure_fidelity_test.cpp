// measure_fidelity on cases with known answers: an output equal to the
// input, an output lifted off it, and charts with known distortion.
#include "core/flatten/measure_fidelity.h"

#include <gtest/gtest.h>

#include "tests/core/flatten/test_surfaces.h"

namespace bicameral {
namespace {

// The plane z = 0 seen through a chart that stretches x by `sx`.
class StretchedPlane final : public FaceChart {
 public:
  explicit StretchedPlane(double sx) : sx_(sx) {}
  Vec2 to_2d(const Vec3& p) const override { return {sx_ * p.x(), p.y()}; }
  Vec3 to_3d(const Vec2& q) const override { return {q.x() / sx_, q.y(), 0}; }
  Vec3 normal_at(const Vec3&) const override { return Vec3::UnitZ(); }
  double stretch_at(const Vec2&) const override { return 1 / std::sqrt(sx_); }

 private:
  double sx_;
};

FaceMesh as_mesh(const Surface& s, const Vec3& shift) {
  FaceMesh m;
  m.face_id = 1;
  for (std::size_t i = 0; i < s.nodes.size(); ++i) m.nodes.push_back(s.nodes[i] + shift), m.node_ids.push_back(i);
  for (const auto& t : s.triangles) m.elements.insert(m.elements.end(), t.begin(), t.end());
  m.zones.assign(s.triangles.size(), Zone::kResidual);
  return m;
}

TEST(MeasureFidelity, OutputEqualToInputIsExact) {
  const Surface s = test::square(10);
  const ChartFidelity f = measure_fidelity(s, test::whole_face(s), as_mesh(s, Vec3::Zero()), StretchedPlane(1));
  EXPECT_NEAR(f.bounding_box_diagonal, std::sqrt(200.0), 1e-9);
  EXPECT_EQ(f.max_node_distance, 0.0);
  EXPECT_EQ(f.max_vertex_distance, 0.0);
  EXPECT_EQ(f.triangles, s.triangles.size());
  EXPECT_EQ(f.flipped_triangles, 0u);
  EXPECT_NEAR(f.max_angle_distortion, 1.0, 1e-9);
  EXPECT_NEAR(f.max_area_distortion, 1.0, 1e-9);
}

TEST(MeasureFidelity, LiftedOutputIsAsFarAsItWasLifted) {
  const Surface s = test::square(10);
  const ChartFidelity f = measure_fidelity(s, test::whole_face(s), as_mesh(s, Vec3(0, 0, 0.25)), StretchedPlane(1));
  EXPECT_NEAR(f.max_node_distance, 0.25, 1e-12);
  EXPECT_NEAR(f.max_vertex_distance, 0.25, 1e-12);
  EXPECT_NEAR(f.max_node_distance_relative, 0.25 / std::sqrt(200.0), 1e-12);
}

TEST(MeasureFidelity, StretchedChartHasThatAngleDistortionAndNoAreaDistortion) {
  const Surface s = test::planar_disc(5, 0.8);
  const ChartFidelity f = measure_fidelity(s, test::whole_face(s), as_mesh(s, Vec3::Zero()), StretchedPlane(2));
  EXPECT_NEAR(f.max_angle_distortion, 2.0, 1e-9);
  EXPECT_NEAR(f.mean_angle_distortion, 2.0, 1e-9);
  EXPECT_NEAR(f.max_area_distortion, 1.0, 1e-9);  // uniform scaling of every area
}

TEST(MeasureFidelity, MirroredChartFlipsEveryTriangle) {
  const Surface s = test::planar_disc(5, 0.8);
  const ChartFidelity f = measure_fidelity(s, test::whole_face(s), as_mesh(s, Vec3::Zero()), StretchedPlane(-1));
  EXPECT_EQ(f.flipped_triangles, s.triangles.size());
}

}  // namespace
}  // namespace bicameral
