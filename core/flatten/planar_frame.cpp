// File: planar_frame.cpp
#include "core/flatten/planar_frame.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"

namespace bicameral {

absl::StatusOr<PlanarFrame> fit_planar_frame(const Surface& surface, const std::vector<int>& triangles,
                                             double relative_tolerance) {
  Vec3 area_normal = Vec3::Zero(), weighted_centroid = Vec3::Zero();
  double area = 0;
  Eigen::AlignedBox3d box;
  for (int t : triangles) {
    const auto& tri = surface.triangles[t];
    const Vec3 &a = surface.nodes[tri[0]], &b = surface.nodes[tri[1]], &c = surface.nodes[tri[2]];
    const Vec3 n = (b - a).cross(c - a);  // twice the area, outward
    area_normal += n;
    area += 0.5 * n.norm();
    weighted_centroid += 0.5 * n.norm() * (a + b + c) / 3.0;
    box.extend(a), box.extend(b), box.extend(c);
  }
  if (triangles.empty() || area <= 0 || area_normal.norm() <= 0)
    return absl::InternalError("fit_planar_frame: a face without area");
  PlanarFrame frame;
  frame.normal = area_normal.normalized();
  frame.origin = weighted_centroid / area;
  // u along the axis least aligned with the normal, for a well-conditioned frame.
  Eigen::Index axis;
  frame.normal.cwiseAbs().minCoeff(&axis);
  frame.u = frame.normal.cross(Vec3::Unit(axis)).normalized();
  frame.v = frame.normal.cross(frame.u);

  const double diagonal = box.diagonal().norm();
  double deviation = 0;
  for (int t : triangles)
    for (int k = 0; k < 3; ++k)
      deviation = std::max(deviation, std::abs((surface.nodes[surface.triangles[t][k]] - frame.origin).dot(frame.normal)));
  if (deviation > relative_tolerance * diagonal)
    return absl::FailedPreconditionError(absl::StrFormat(
        "the face is not planar (a node lies %.6g from its best plane, %.3g of its size)", deviation,
        deviation / diagonal));
  return frame;
}

}  // namespace bicameral
