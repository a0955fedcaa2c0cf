// File: mesh_face.cpp
// One face: chart → node loops in 2D → front mesher → back to 3D → quality.
#include "core/pipeline/mesh_face.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/boundary/loop_segments.h"
#include "core/flatten/face_chart.h"
#include "core/front/mesh_planar_domain.h"
#include "core/mesh/status_macros.h"
#include "core/quality/measure_quality.h"

namespace bicameral {
namespace {

// The boundary nodes of a face, loop by loop, as the front mesher takes them.
struct FaceLoops {
  PlanarDomain domain;
  std::vector<std::int64_t> node_ids;  // global id of each loop node
  std::vector<Vec3> points3;           // exact 3D position of each loop node
  std::size_t boundary_nodes = 0;      // loop nodes; embedded nodes follow them in domain.points
  std::vector<Vec3> embedded;          // exact 3D position of each embedded (source) node
};

double signed_area(const std::vector<Vec2>& pts, const std::vector<int>& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = pts[loop[i]];
    const Vec2& q = pts[loop[(i + 1) % loop.size()]];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

// The face's loops in its chart, outer loop first and counter-clockwise,
// plus each face-interior source as an embedded node (no loop uses it).
absl::StatusOr<FaceLoops> face_loops(const PreparedSurface& prepared, int face_index, const FaceChart& chart) {
  const TopoFace& face = prepared.topology.faces[face_index];
  BICAMERAL_ASSIGN_OR_RETURN(const auto loops, face_loop_nodes(face, prepared.boundary));
  FaceLoops out;
  std::vector<double> areas;
  for (const auto& loop : loops) {
    std::vector<int> indices;
    for (const LoopNode& node : loop) {
      indices.push_back(static_cast<int>(out.node_ids.size()));
      out.node_ids.push_back(node.id);
      out.points3.push_back(node.point);
      out.domain.points.push_back(chart.to_2d(node.point));
    }
    if (indices.size() < 3)
      return absl::InternalError(absl::StrFormat("face %d: a boundary loop has %d nodes", face.id, indices.size()));
    areas.push_back(signed_area(out.domain.points, indices));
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
  for (const SourcePoint& src : prepared.virtual_geometry.sources)
    if (src.kind == SourceKind::kFacePoint && src.face == face_index) {
      out.embedded.push_back(src.position);
      out.domain.points.push_back(chart.to_2d(src.position));
    }
  return out;
}

// The bicameral size field seen in a face's chart: the 3D size at the
// surface point, divided by the chart's stretch there.
class ChartSizeField2 final : public SizeField2 {
 public:
  ChartSizeField2(const SourceSizeField& field, const FaceChart& chart) : field_(field), chart_(chart) {}
  double size_at(const Vec2& q) const override { return field_.size_at(chart_.to_3d(q)) / chart_.stretch_at(q); }

 private:
  const SourceSizeField& field_;
  const FaceChart& chart_;
};

FaceMesh to_face_mesh(const TopoFace& face, int face_index, const FaceLoops& loops, const TriMesh2& mesh2,
                      const FaceChart& chart) {
  FaceMesh out;
  out.face_id = face.id;
  out.element_type = ElementType::kTriangle;
  const std::size_t nb = loops.boundary_nodes;
  out.node_ids.reserve(mesh2.points.size());
  out.nodes.reserve(mesh2.points.size());
  const std::int64_t base = static_cast<std::int64_t>(face_index + 1) << kFaceIdShift;
  for (std::size_t i = 0; i < mesh2.points.size(); ++i) {
    if (i < nb) {
      out.node_ids.push_back(loops.node_ids[i]);
      out.nodes.push_back(loops.points3[i]);  // exact, shared with the neighbour face
    } else {
      out.node_ids.push_back(base + static_cast<std::int64_t>(i - nb));
      const std::size_t k = i - nb;  // embedded sources keep their exact position
      out.nodes.push_back(k < loops.embedded.size() ? loops.embedded[k] : chart.to_3d(mesh2.points[i]));
    }
  }
  out.elements.reserve(3 * mesh2.triangles.size());
  for (const auto& t : mesh2.triangles) out.elements.insert(out.elements.end(), t.begin(), t.end());
  out.zones.assign(mesh2.triangles.size(), Zone::kResidual);
  return out;
}

}  // namespace

absl::StatusOr<FaceResult> mesh_face(const PreparedSurface& prepared, int face_index, const CancelToken* cancel) {
  const auto start = std::chrono::steady_clock::now();
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  const TopoFace& face = prepared.topology.faces.at(face_index);
  BICAMERAL_ASSIGN_OR_RETURN(const std::unique_ptr<FaceChart> chart, chart_face(prepared.surface, face));
  BICAMERAL_ASSIGN_OR_RETURN(FaceLoops loops, face_loops(prepared, face_index, *chart));

  const ChartSizeField2 size(*prepared.size_field, *chart);
  FrontOptions front;
  front.smoothing_passes = prepared.options.smoothing ? 3 : 0;
  auto mesh2 = mesh_planar_domain(loops.domain, size, front, cancel);
  if (!mesh2.ok())
    return absl::Status(mesh2.status().code(), absl::StrFormat("face %d: %s", face.id, mesh2.status().message()));

  FaceResult result;
  result.mesh = to_face_mesh(face, face_index, loops, *mesh2, *chart);
  result.quality = measure_quality(
      result.mesh, [&](const Vec3& p) { return prepared.size_field->size_at(p); },
      [&](const Vec3& p) { return chart->normal_at(p); });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bicameral
