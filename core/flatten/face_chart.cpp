// File: face_chart.cpp
// Picks the chart of a face: planar faces keep their own plane and skip the
// flattening solve; curved faces are flattened (flatten_face.h).
#include "absl/strings/str_format.h"
#include "core/flatten/face_chart.h"
#include "core/flatten/flattened_chart.h"
#include "core/flatten/planar_frame.h"
#include "core/mesh/planar_tolerance.h"

namespace bicameral {
namespace {

class PlanarChart final : public FaceChart {
 public:
  explicit PlanarChart(const PlanarFrame& frame) : frame_(frame) {}
  Vec2 to_2d(const Vec3& p) const override { return frame_.to_2d(p); }
  Vec3 to_3d(const Vec2& q) const override { return frame_.to_3d(q); }
  Vec3 normal_at(const Vec3&) const override { return frame_.normal; }
  double stretch_at(const Vec2&) const override { return 1.0; }
  bool planar() const override { return true; }

 private:
  PlanarFrame frame_;
};

}  // namespace

absl::StatusOr<std::unique_ptr<FaceChart>> chart_face(const Surface& surface, const TopoFace& face) {
  auto frame = fit_planar_frame(surface, face.triangles, kPlanarRelativeTolerance);
  if (frame.ok()) return std::unique_ptr<FaceChart>(new PlanarChart(*frame));
  if (frame.status().code() != absl::StatusCode::kFailedPrecondition)
    return absl::Status(frame.status().code(), absl::StrFormat("face %d: %s", face.id, frame.status().message()));
  auto flattening = flatten_face(surface, face);  // its errors name the face
  if (!flattening.ok()) return flattening.status();
  return std::unique_ptr<FaceChart>(new FlattenedChart(*flattening));
}

}  // namespace bicameral
