// File: face_loops.cpp
#include "core/pipeline/face_loops.h"

#include <cmath>

#include "absl/strings/str_format.h"
#include "core/geom/polygon_area.h"

namespace bicameral {

PlanarDomain FaceLoops::boundary() const {
  PlanarDomain face;
  face.points.assign(domain.points.begin(), domain.points.begin() + boundary_nodes);
  face.loops = domain.loops;
  return face;
}

absl::StatusOr<FaceLoops> face_loops(const TopoFace& face, int face_index, const FaceChart& chart,
                                     const std::vector<std::vector<LoopNode>>& loops, const VirtualGeometry& vg) {
  FaceLoops out;
  std::vector<double> areas;
  for (const auto& loop : loops) {
    std::vector<int> indices;
    for (const LoopNode& node : loop) {
      indices.push_back(static_cast<int>(out.node_ids.size()));
      out.node_ids.push_back(node.id);
      out.points3.push_back(node.curve_point);
      out.moved3.push_back(node.moved());
      out.domain.points.push_back(chart.to_2d(node.point));
    }
    if (indices.size() < 3)
      return absl::InternalError(absl::StrFormat("face %d: a boundary loop has %d nodes", face.id, indices.size()));
    areas.push_back(loop_signed_area(out.domain.points, indices));
    out.domain.loops.push_back(std::move(indices));
  }
  // The outer loop encloses the largest area and runs counter-clockwise.
  std::size_t outer = 0;
  for (std::size_t i = 1; i < areas.size(); ++i)
    if (std::abs(areas[i]) > std::abs(areas[outer])) outer = i;
  std::swap(out.domain.loops[0], out.domain.loops[outer]);
  std::swap(areas[0], areas[outer]);
  for (std::size_t i = 0; i < areas.size(); ++i)
    if ((i == 0) != (areas[i] > 0))
      return absl::FailedPreconditionError(absl::StrFormat(
          "face %d: loop %d is oriented against the face (%s loop with signed area %g)", face.id, i,
          i == 0 ? "outer" : "inner", areas[i]));
  out.boundary_nodes = out.node_ids.size();
  for (std::size_t k = 0; k < vg.sources.size(); ++k)
    if (vg.sources[k].kind == SourceKind::kFacePoint && vg.sources[k].face == face_index) {
      out.embedded_source.push_back(static_cast<int>(k));
      out.domain.points.push_back(chart.to_2d(vg.sources[k].position));
    }
  return out;
}

}  // namespace bicameral
