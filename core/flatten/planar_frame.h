// File: planar_frame.h
// A planar face's own 2D frame: the plane through its tessellation, with the
// normal pointing to the outside of the face (the side its triangles are
// counter-clockwise from). Planar faces are meshed in this frame directly;
// curved faces need the flattening solve instead (DESIGN.md §5).
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/surface.h"

namespace bicameral {

struct PlanarFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 u = Vec3::UnitX(), v = Vec3::UnitY(), normal = Vec3::UnitZ();  // orthonormal, u x v = normal

  Vec2 to_2d(const Vec3& p) const { return {(p - origin).dot(u), (p - origin).dot(v)}; }
  Vec3 to_3d(const Vec2& q) const { return origin + q.x() * u + q.y() * v; }
};

// Fits the plane of the given triangles (area-weighted normal through the
// area centroid) and checks that every node lies on it.
// @param[in] triangles  indices into surface.triangles of one face
// @param[in] relative_tolerance  largest node distance from the plane, as a
//            share of the face's bounding-box diagonal
// @return the frame; FailedPrecondition for a face that is not planar
//         (chart_face then flattens it), naming the deviation; Internal for
//         a face without area.
absl::StatusOr<PlanarFrame> fit_planar_frame(const Surface& surface, const std::vector<int>& triangles,
                                             double relative_tolerance);

}  // namespace bicameral
