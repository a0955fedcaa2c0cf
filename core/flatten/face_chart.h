// File: face_chart.h
// A face's chart: the 2D domain a face is meshed in, and the way back to the
// surface. Planar faces use their own plane (planar_frame.h); curved faces
// a flattening of their tessellation (DESIGN.md §5). The per-face job only
// sees this interface, so chambers and the residual mesher work on curved
// faces unchanged.
#pragma once

#include <memory>

#include "absl/status/statusor.h"
#include "core/geom/vec.h"
#include "core/mesh/size_field.h"
#include "core/mesh/surface.h"
#include "core/topology/topology.h"

namespace bicameral {

class FaceChart {
 public:
  virtual ~FaceChart() = default;
  // Chart coordinates of a point of the face (a boundary node, a source).
  virtual Vec2 to_2d(const Vec3& p) const = 0;
  // The surface point of chart coordinates q inside the face's domain.
  virtual Vec3 to_3d(const Vec2& q) const = 0;
  // The point of chart coordinates q on the smooth surface the face's input
  // triangles sample (FlattenedChart: a Phong point); to_3d on a plane.
  virtual Vec3 to_surface(const Vec2& q) const { return to_3d(q); }
  // Outward unit normal of the face near the surface point p.
  virtual Vec3 normal_at(const Vec3& p) const = 0;
  // Length on the surface of a unit step in the chart at q (1 for planar
  // faces): a size h in 3D is h / stretch_at(q) in the chart.
  virtual double stretch_at(const Vec2& q) const = 0;
  // True for a face's own plane: the chart is exact (no distortion, nodes on
  // the face by construction), so there is no fidelity to measure.
  virtual bool planar() const { return false; }
};

// A surface size field seen in a face's chart: the size at the surface
// point, divided by the chart's stretch there. Holds references: both must
// outlive it.
class ChartSizeField2 final : public SizeField2 {
 public:
  ChartSizeField2(const SizeField3& field, const FaceChart& chart) : field_(field), chart_(chart) {}
  double size_at(const Vec2& q) const override { return field_.size_at(chart_.to_3d(q)) / chart_.stretch_at(q); }

 private:
  const SizeField3& field_;
  const FaceChart& chart_;
};

// The chart of one face: its plane when the face is planar (no solve), else
// the flattening of its tessellation (flatten_face.h, flattened_chart.h).
// @return the chart; FailedPrecondition naming the face when a curved face
//         is not a disc with holes: a closed face without boundary
//         (sphere-like, "face N cannot be flattened: it is closed ..."), a
//         face with a handle, in several pieces, or pinched; Internal when
//         every flattening attempt folds.
absl::StatusOr<std::unique_ptr<FaceChart>> chart_face(const Surface& surface, const TopoFace& face);

}  // namespace bicameral
