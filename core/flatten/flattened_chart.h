// File: flattened_chart.h
// The chart of a curved face from its flattening (flatten_face.h): the
// FaceChart the per-face job meshes in.
//
// * to_2d(p): the input triangle nearest to p (3D grid), barycentric there.
//   A boundary node lies on an input boundary segment, so its nearest point
//   is on that segment and it lands on the chart's boundary segment.
// * to_3d(q): the chart triangle holding q (uv_locator.h), barycentric on
//   its input triangle: every node lies on the input surface (to rounding).
// * to_surface(q): to_3d's point on the smooth surface the face's triangles
//   sample (smooth_surface.h, corner normals over the face's triangles): a
//   mesh node lies on the curved surface the input approximates, not on
//   its facets.
// * normal_at(p): the normal of the input triangle nearest to p, oriented
//   like the face's triangles.
// * stretch_at(q): the isotropic 3D/2D length ratio, sqrt(area3/area2) over
//   the ring of input triangles at each node, interpolated linearly. It is
//   the geometric mean sqrt(σ1 σ2) of the map's singular values, so a chart
//   edge of length l becomes a surface edge between l·σ2 and l·σ1: against
//   the isotropic target its length is off by a factor within
//   [1/sqrt(k), sqrt(k)], k = σ1/σ2 the local anisotropy (1 for a conformal
//   map; measure_fidelity reports it). The conformal-first flattening keeps
//   k near 1 except near the corners of a fixed-boundary fallback map.
#pragma once

#include <vector>

#include "core/flatten/face_chart.h"
#include "core/flatten/flatten_face.h"
#include "core/flatten/triangle_grid3.h"
#include "core/flatten/uv_locator.h"

namespace bicameral {

class FlattenedChart final : public FaceChart {
 public:
  // Takes the flattening's real nodes and triangles; the virtual ones are
  // dropped (they only steered the solve).
  explicit FlattenedChart(const Flattening& flattening);
  FlattenedChart(const FlattenedChart&) = delete;
  FlattenedChart& operator=(const FlattenedChart&) = delete;

  Vec2 to_2d(const Vec3& p) const override;
  Vec3 to_3d(const Vec2& q) const override;
  Vec3 to_surface(const Vec2& q) const override;
  Vec3 normal_at(const Vec3& p) const override;
  double stretch_at(const Vec2& q) const override;

  FlattenMethod method() const { return method_; }

 private:
  TriangleGrid3 surface_;  // the face's real nodes and triangles in 3D
  UvLocator chart_;        // the same nodes and triangles in the chart
  std::vector<Vec3> normals_;       // per triangle
  std::vector<Vec3> node_normals_;  // per node, angle-weighted over its triangles
  std::vector<double> node_stretch_;
  FlattenMethod method_;
};

}  // namespace bicameral
