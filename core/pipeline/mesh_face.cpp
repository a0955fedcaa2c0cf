// File: mesh_face.cpp
// One face: chart → node loops in 2D → local chambers (when the face has
// any) → front mesher on the residual → back to 3D → quality.
#include "core/geom/polygon_area.h"
#include "core/pipeline/mesh_face.h"

#include <chrono>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/boundary/loop_segments.h"
#include "core/chamber/chamber_size_field.h"
#include "core/chamber/chamber_template.h"
#include "core/chamber/face_chambers.h"
#include "core/chamber/grow_chambers.h"
#include "core/chamber/relax_chambers.h"
#include "core/chamber/residual_domains.h"
#include "core/flatten/face_chart.h"
#include "core/front/mesh_planar_domain.h"
#include "core/geom/predicates.h"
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


// ---- Local chambers (core/chamber) ---------------------------------------
// A face with chambers is meshed in two chambers: the layered local chambers
// first, then the residual domains they leave, each by the front mesher.
// The residual's loops include the chambers' free edges, so the front
// mesher's smoothing (which fixes every loop node) never moves a chamber
// node.

// The layered chambers' size field seen in a face's chart (chamber_size_field.h).
class ChamberChartSize final : public SizeField2 {
 public:
  ChamberChartSize(const ChamberSizeField& field, const FaceChart& chart) : field_(field), chart_(chart) {}
  double size_at(const Vec2& q) const override { return field_.size_at(chart_.to_3d(q)) / chart_.stretch_at(q); }

 private:
  const ChamberSizeField& field_;
  const FaceChart& chart_;
};

// The face's chambers, from its loop segments.
absl::StatusOr<std::vector<LocalChamber>> chambers_of_face(const PreparedSurface& prepared, int face_index,
                                                          const FaceChart& chart, const FaceLoops& face_loops) {
  if (prepared.sizing.local_controls.empty()) return std::vector<LocalChamber>{};
  const TopoFace& face = prepared.topology.faces[face_index];
  BICAMERAL_ASSIGN_OR_RETURN(const auto loops, face_loop_nodes(face, prepared.boundary));
  std::vector<int> first_point;
  int next = 0;
  for (const auto& loop : loops) first_point.push_back(next), next += static_cast<int>(loop.size());
  const auto segments = find_loop_segments(face_index, loops, prepared.boundary, prepared.virtual_geometry,
                                           prepared.sizing.local_controls);
  const std::vector<Vec2> points(face_loops.domain.points.begin(),
                                 face_loops.domain.points.begin() + face_loops.boundary_nodes);
  return face_chambers(segments, loops, first_point, prepared.virtual_geometry, prepared.sizing.local_controls,
                       chart, points);
}

// A planar mesh with the zone of each triangle and, per point, the control
// whose face-interior source it is (exact 3D position), else -1.
struct ZonedMesh2 {
  TriMesh2 mesh;
  std::vector<Zone> zones;
  std::vector<int> source_of_point;
};

// Appends one residual domain's mesh; its loop (and embedded) points are
// already in `out`, at the indices `global`.
void append_residual(const TriMesh2& m2, const std::vector<int>& global, ZonedMesh2& out) {
  std::vector<int> index(m2.points.size());
  for (std::size_t i = 0; i < m2.points.size(); ++i) {
    if (i < global.size()) {
      index[i] = global[i];
      continue;
    }
    index[i] = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(m2.points[i]);
    out.source_of_point.push_back(-1);
  }
  for (const auto& t : m2.triangles) {
    out.mesh.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
    out.zones.push_back(Zone::kResidual);
  }
}

// An interior source whose chamber kept nothing (it sits too close to the
// boundary or another chamber) is embedded in the residual domain holding it,
// as without chambers.
void embed_lost_sources(const std::vector<LocalChamber>& chambers, const ChamberMesh& cm,
                        std::vector<ResidualDomain>& domains, ZonedMesh2& out) {
  std::vector<char> kept(chambers.size(), 0);
  for (int c : cm.chamber_of) kept[c] = 1;
  for (std::size_t c = 0; c < chambers.size(); ++c) {
    if (kept[c] || chambers[c].kind != SourceKind::kFacePoint) continue;
    for (ResidualDomain& rd : domains) {
      auto inside = [&](const std::vector<int>& loop) {
        int w = 0;  // winding number, exact side tests
        const Vec2& q = chambers[c].source;
        for (std::size_t i = 0; i < loop.size(); ++i) {
          const Vec2& a = rd.domain.points[loop[i]];
          const Vec2& b = rd.domain.points[loop[(i + 1) % loop.size()]];
          if (a.y() <= q.y() && b.y() > q.y() && orient2d(a, b, q) == Orientation::kPositive) ++w;
          if (b.y() <= q.y() && a.y() > q.y() && orient2d(a, b, q) == Orientation::kNegative) --w;
        }
        return w != 0;
      };
      bool in = inside(rd.domain.loops[0]);
      for (std::size_t h = 1; in && h < rd.domain.loops.size(); ++h) in = !inside(rd.domain.loops[h]);
      if (!in) continue;
      rd.domain.points.push_back(chambers[c].source);
      rd.point_index.push_back(static_cast<int>(out.mesh.points.size()));
      out.mesh.points.push_back(chambers[c].source);
      out.source_of_point.push_back(chambers[c].control);
      break;
    }
  }
}

absl::StatusOr<ZonedMesh2> mesh_with_chambers(const FaceLoops& loops, const std::vector<LocalChamber>& chambers,
                                              const SizeField2& size, const FrontOptions& front,
                                              const CancelToken* cancel) {
  PlanarDomain face;
  face.points.assign(loops.domain.points.begin(), loops.domain.points.begin() + loops.boundary_nodes);
  face.loops = loops.domain.loops;
  std::vector<ChamberTemplate> templates;
  for (const LocalChamber& c : chambers) {
    auto t = build_chamber_template(c, face.points);
    if (!t.ok())
      return absl::Status(t.status().code(),
                          absl::StrFormat("sizing.local_controls[%d]: %s", c.control, t.status().message()));
    templates.push_back(*std::move(t));
  }
  BICAMERAL_ASSIGN_OR_RETURN(ChamberMesh cm, grow_chambers(face, chambers, templates, GrowOptions{}, cancel));
  // Relaxed chambers, unless their fronts no longer bound simple loops (a
  // front node moved across a narrow notch): then the chambers as laid.
  ChamberMesh relaxed = cm;
  relax_chambers(relaxed);
  auto relaxed_domains = residual_domains(face, relaxed);
  if (relaxed_domains.ok()) cm = std::move(relaxed);
  BICAMERAL_ASSIGN_OR_RETURN(std::vector<ResidualDomain> domains,
                             relaxed_domains.ok() ? std::move(relaxed_domains) : residual_domains(face, cm));
  ZonedMesh2 out;
  out.mesh.points = cm.points;
  out.source_of_point.assign(cm.domain_points, -1);
  out.source_of_point.insert(out.source_of_point.end(), cm.source_of_node.begin(), cm.source_of_node.end());
  for (const auto& t : cm.triangles) out.mesh.triangles.push_back(t);
  out.zones.assign(cm.triangles.size(), Zone::kChamber);
  embed_lost_sources(chambers, cm, domains, out);
  for (const ResidualDomain& rd : domains) {
    BICAMERAL_ASSIGN_OR_RETURN(const TriMesh2 m2, mesh_planar_domain(rd.domain, size, front, cancel));
    append_residual(m2, rd.point_index, out);
  }
  return out;
}

FaceMesh to_face_mesh_zoned(const TopoFace& face, int face_index, const FaceLoops& loops, const ZonedMesh2& m,
                            const VirtualGeometry& vg, const FaceChart& chart) {
  FaceMesh out;
  out.face_id = face.id;
  out.element_type = ElementType::kTriangle;
  const std::size_t nb = loops.boundary_nodes;
  const std::int64_t base = static_cast<std::int64_t>(face_index + 1) << kFaceIdShift;
  for (std::size_t i = 0; i < m.mesh.points.size(); ++i) {
    if (i < nb) {
      out.node_ids.push_back(loops.node_ids[i]);
      out.nodes.push_back(loops.points3[i]);  // exact, shared with the neighbour face
      continue;
    }
    out.node_ids.push_back(base + static_cast<std::int64_t>(i - nb));
    const int src = m.source_of_point[i];
    out.nodes.push_back(src >= 0 ? vg.sources[src].position : chart.to_3d(m.mesh.points[i]));
  }
  for (const auto& t : m.mesh.triangles) out.elements.insert(out.elements.end(), t.begin(), t.end());
  out.zones = m.zones;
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
  BICAMERAL_ASSIGN_OR_RETURN(const std::vector<LocalChamber> chambers, chambers_of_face(prepared, face_index, *chart, loops));
  // Layered chambers bring their own spacing (nullptr when there are none).
  BICAMERAL_ASSIGN_OR_RETURN(const std::unique_ptr<ChamberSizeField> layered,
                             ChamberSizeField::create(prepared.sizing, prepared.virtual_geometry));
  std::unique_ptr<ChamberChartSize> layered_size;
  if (layered) layered_size = std::make_unique<ChamberChartSize>(*layered, *chart);

  FaceResult result;
  if (chambers.empty()) {
    auto mesh2 = mesh_planar_domain(loops.domain, size, front, cancel);
    if (!mesh2.ok())
      return absl::Status(mesh2.status().code(), absl::StrFormat("face %d: %s", face.id, mesh2.status().message()));
    result.mesh = to_face_mesh(face, face_index, loops, *mesh2, *chart);
  } else {
    auto zoned = mesh_with_chambers(loops, chambers, layered_size ? static_cast<const SizeField2&>(*layered_size) : size,
                                    front, cancel);
    if (!zoned.ok())
      return absl::Status(zoned.status().code(), absl::StrFormat("face %d: %s", face.id, zoned.status().message()));
    result.mesh = to_face_mesh_zoned(face, face_index, loops, *zoned, prepared.virtual_geometry, *chart);
  }
  result.quality = measure_quality(
      result.mesh, [&](const Vec3& p) { return layered ? layered->size_at(p) : prepared.size_field->size_at(p); },
      [&](const Vec3& p) { return chart->normal_at(p); });
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace bicameral
