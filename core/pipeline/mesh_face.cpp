// File: mesh_face.cpp
// One face, as the paper meshes it: chart -> node loops in 2D -> local
// chambers (chamber I) -> the residual (chamber II) -> quads (all-quad
// faces) -> back to 3D -> quality. Each step is a function of its stage's
// folder; this file only passes their results on.
#include "core/pipeline/mesh_face.h"

#include <algorithm>
#include <chrono>

#include "absl/strings/str_format.h"
#include "core/chamber/chamber_chart.h"
#include "core/chamber/face_chambers.h"
#include "core/chamber/lay_chambers.h"
#include "core/flatten/face_chart.h"
#include "core/flatten/map_back.h"
#include "core/flatten/node_size_field.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/face_checks.h"
#include "core/pipeline/face_loops.h"
#include "core/pipeline/face_pieces.h"
#include "core/pipeline/mesh_pieces.h"
#include "core/pipeline/parallel_within.h"
#include "core/quad/coarse_loops.h"
#include "core/quad/mesh_quad_domain.h"
#include "core/quality/measure_quality.h"
#include "core/residual/mesh_residual.h"
#include "core/sizing/element_sizes.h"

namespace bicameral {
namespace {

// Smoothing passes of the front mesher.
constexpr int kFrontSmoothingPasses = 6;

absl::Status on_face(const TopoFace& face, const absl::Status& status) {
  return absl::Status(status.code(), absl::StrFormat("face %d: %s", face.id, status.message()));
}

// The face's points as the chambers left them, or, without chambers, its
// loop nodes and embedded sources as one residual domain.
LaidChambers without_chambers(const FaceLoops& loops) {
  LaidChambers out;
  out.mesh.mesh.points = loops.domain.points;
  out.mesh.source_of_point.assign(loops.domain.points.size(), -1);
  for (std::size_t k = 0; k < loops.embedded_source.size(); ++k)
    out.mesh.source_of_point[loops.boundary_nodes + k] = loops.embedded_source[k];
  ResidualDomain whole;
  whole.domain = loops.domain;
  for (std::size_t i = 0; i < loops.domain.points.size(); ++i) whole.point_index.push_back(static_cast<int>(i));
  out.residual.push_back(std::move(whole));
  return out;
}

// Where each planar node comes from: the loop nodes (and, in a quad face,
// the boundary midpoints) are shared with the neighbouring faces; sources
// have their exact position.
std::vector<NodeOrigin> node_origins(const FaceLoops& loops, const ZonedMesh2& zoned, const VirtualGeometry& vg,
                                     const CoarseLoops* coarse, std::size_t points) {
  std::vector<NodeOrigin> origins(points);
  for (std::size_t i = 0; i < loops.boundary_nodes; ++i)
    origins[i] = {loops.node_ids[i], true, loops.points3[i], loops.moved3[i]};
  for (std::size_t i = loops.boundary_nodes; i < zoned.source_of_point.size(); ++i)
    if (zoned.source_of_point[i] >= 0) origins[i] = {-1, true, vg.sources[zoned.source_of_point[i]].position};
  if (coarse) {
    const std::size_t first = zoned.mesh.points.size();
    for (std::size_t k = 0; k < coarse->midpoints.size(); ++k)
      origins[first + k] = {coarse->midpoints[k].id, true, coarse->midpoints[k].curve_point,
                            coarse->midpoints[k].moved()};
  }
  return origins;
}

// The geometric sizes of the face in its chart, times `factor`; null where
// the geometry asks for nothing finer than s_g on the face.
std::unique_ptr<NodeSizeField2> face_geometric_sizes(const PreparedSurface& prepared, const TopoFace& face,
                                                     const FaceChart& chart, double factor) {
  if (!prepared.geometric_sizes) return nullptr;
  const std::vector<double>& h = prepared.geometric_sizes->node_size;
  bool finer = false;
  for (int t : face.triangles)
    for (int n : prepared.surface.triangles[t]) finer = finer || h[n] < prepared.sizing.global_size;
  if (!finer) return nullptr;
  return std::make_unique<NodeSizeField2>(prepared.surface, face, h, chart, factor);
}

}  // namespace

// Quality against the size the face was meshed for (with the geometric
// sizes underneath), fidelity for a curved face.
void measure_into(const PreparedSurface& prepared, int face_index, const FaceChart& chart, FaceResult& result,
                  const CancelToken* cancel) {
  const TopoFace& face = prepared.topology.faces[face_index];
  const SizeField3& target = prepared.target_size_field();
  const std::unique_ptr<NodeSizeField2> geometric = face_geometric_sizes(prepared, face, chart, 1.0);
  const std::vector<SharpCorner> corners = prepared.geometric_sizes
                                               ? face_corners(prepared.geometric_sizes->corners, face_index)
                                               : std::vector<SharpCorner>{};
  const auto size = [&](const Vec3& p) {
    const double h = std::min(target.size_at(p), corner_size_at(corners, prepared.surface, p));
    return geometric ? std::min(h, geometric->model_size_at(chart.to_2d(p))) : h;
  };
  // The element metrics in blocks on the face job's arena: one large face
  // would measure on one core while the others wait.
  result.quality = measure_quality(result.mesh, size, [&](const Vec3& p) { return chart.normal_at(p); }, cancel,
                                   parallel_within);
  if (cancel != nullptr && !cancel->check().ok()) return;
  if (!chart.planar()) {
    result.curved = true;
    result.fidelity = measure_fidelity(prepared.surface, face, result.mesh, chart, cancel);
  }
}

namespace {

// The request's field with the geometric sizes underneath (null: none), for
// the pieces' estimate and their chords.
class SmallerSizeField2 final : public SizeField2 {
 public:
  SmallerSizeField2(const SizeField2& a, const SizeField2* b) : a_(a), b_(b) {}
  double size_at(const Vec2& p) const override {
    const double h = a_.size_at(p);
    return b_ != nullptr ? std::min(h, b_->size_at(p)) : h;
  }

 private:
  const SizeField2& a_;
  const SizeField2* b_;
};

// Chambers and residual of one face, or of one piece of it (face_pieces.h):
// its zoned mesh over its own points (loop nodes, embedded points) first.
absl::StatusOr<ZonedMesh2> mesh_chambers_and_residual(const PreparedSurface& prepared, const TopoFace& face,
                                                      const FaceChart& chart, const FaceLoops& loops,
                                                      const std::vector<LocalChamber>& chambers,
                                                      const ResidualSizing& residual, const FrontOptions& front,
                                                      const GrowOptions& grow, const CancelToken* cancel) {
  const PlanarDomain boundary = loops.boundary();
  LaidChambers laid;
  if (chambers.empty()) {
    laid = without_chambers(loops);
  } else {
    BICAMERAL_ASSIGN_OR_RETURN(const auto own,
                               chamber_charts(prepared.surface, face, chart, chambers, boundary.points, cancel));
    auto l = lay_chambers(boundary, chambers, chart, own, cancel, grow);
    if (!l.ok()) return on_face(face, l.status());
    laid = *std::move(l);
  }
  if (absl::Status s = mesh_residual(laid.residual, residual, front, cancel, laid.mesh); !s.ok())
    return on_face(face, s);
  return std::move(laid.mesh);
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

absl::StatusOr<MeshedFace> mesh_face_only(const PreparedSurface& prepared, int face_index, const CancelToken* cancel) {
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  const TopoFace& face = prepared.topology.faces.at(face_index);
  const SizingRequest& sizing = prepared.sizing;
  const VirtualGeometry& vg = prepared.virtual_geometry;
  const bool quads = sizing.element_type == ElementType::kQuad;

  // The chart and the loops: a quad face is meshed as triangles on every
  // other boundary node (coarse_loops.h).
  BICAMERAL_ASSIGN_OR_RETURN(std::unique_ptr<FaceChart> chart, chart_face(prepared.surface, face));
  BICAMERAL_ASSIGN_OR_RETURN(const auto node_loops, face_loop_nodes(face, prepared.boundary));
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  CoarseLoops coarse;
  if (quads) {
    BICAMERAL_ASSIGN_OR_RETURN(coarse, coarsen_loops(node_loops, face.id));
  }
  const auto& mesh_loops = quads ? coarse.loops : node_loops;
  BICAMERAL_ASSIGN_OR_RETURN(const FaceLoops loops, face_loops(face, face_index, *chart, mesh_loops, vg));
  const PlanarDomain boundary = loops.boundary();
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));

  // Chamber I, then chamber II (the residual H-shock field, in triangle
  // units), on the whole face or, for a large one, on each of its pieces.
  const std::vector<LocalChamber> chambers =
      face_chambers(face_index, mesh_loops, prepared.boundary, vg, sizing, *chart, boundary.points);
  const ChartSizeField2 target(prepared.target_size_field(), *chart);
  const ScaledSizeField2 analytic(target, triangle_size_factor(sizing.element_type));
  const std::unique_ptr<NodeSizeField2> geometric =
      face_geometric_sizes(prepared, face, *chart, triangle_size_factor(sizing.element_type));
  const ResidualSizing residual =
      face_residual_sizing(sizing, analytic, boundary.points, *chart, cancel, geometric.get());
  FrontOptions front;
  front.smoothing_passes = prepared.options.smoothing ? kFrontSmoothingPasses : 0;
  if (quads) front = right_angled_front(front);
  // Finer wins where zones overlap, and where the geometry asks for less
  // (a small hole's curvature): no chamber triangle is laid much coarser
  // than the other controls' laws or the geometric sizes (chamber units:
  // chart lengths, a quad face's triangles).
  GrowOptions grow;
  if (sizing.local_controls.size() > 1 || geometric)
    grow.finer_size = [&](int control, const Vec2& q) {
      double h = prepared.finest_refining_without(chart->to_3d(q), control);
      if (geometric) {
        const double g = geometric->model_size_at(q);
        if (g < sizing.global_size) h = std::min(h, g);
      }
      return triangle_size_factor(sizing.element_type) * h / chart->stretch_at(q);
    };
  const MeshPart mesh_part = [&](const FaceLoops& part, const std::vector<LocalChamber>& part_chambers) {
    return mesh_chambers_and_residual(prepared, face, *chart, part, part_chambers, residual, front, grow, cancel);
  };
  const MeshDomains mesh_domains = [&](const std::vector<ResidualDomain>& domains, ZonedMesh2& out) {
    return mesh_residual(domains, residual, front, cancel, out);
  };
  SplitOptions split;
  split.max_piece_elements = prepared.options.max_piece_elements;
  const SmallerSizeField2 piece_sizes(analytic, geometric.get());
  BICAMERAL_ASSIGN_OR_RETURN(const FacePieces pieces, split_face(loops, chambers, piece_sizes, residual.cap(),
                                                                  residual.gradient(), split, cancel));
  absl::StatusOr<ZonedMesh2> meshed =
      pieces.pieces.empty()
          ? mesh_part(loops, chambers)
          : mesh_pieces(loops, pieces, mesh_part, mesh_domains, front.right_angled() ? 0 : front.smoothing_passes,
                        cancel);
  if (!meshed.ok()) return meshed.status();
  ZonedMesh2& zoned = *meshed;
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));

  // Quads, then back to 3D.
  PlanarFaceMesh planar;
  if (quads) {
    QuadDomainOptions options;
    options.smoothing = prepared.options.smoothing;
    auto q = mesh_quad_domain(zoned, static_cast<int>(loops.boundary_nodes), coarse_midpoints(coarse, *chart),
                              options, cancel);
    if (!q.ok()) return on_face(face, q.status());
    planar.element_type = ElementType::kQuad;
    planar.origins = node_origins(loops, zoned, vg, &coarse, q->points.size());
    planar.points = std::move(q->points);
    for (const auto& Q : q->quads) planar.elements.insert(planar.elements.end(), Q.begin(), Q.end());
    for (int p : q->parent) planar.zones.push_back(zoned.zones[p]);
  } else {
    planar.origins = node_origins(loops, zoned, vg, nullptr, zoned.mesh.points.size());
    planar.points = std::move(zoned.mesh.points);
    for (const auto& t : zoned.mesh.triangles) planar.elements.insert(planar.elements.end(), t.begin(), t.end());
    planar.zones = std::move(zoned.zones);
  }
  MeshedFace out;
  // Pieces of a cut closed face keep the input's facets: each piece's chart
  // would see other corner normals at the seam, which would show.
  bool on_surface = !chart->planar();
  for (const FaceLoop& loop : face.loops)
    for (const EdgeUse& use : loop.uses) on_surface = on_surface && !prepared.topology.edges[use.edge].seam;
  out.mesh = map_back(face.id, std::move(planar), *chart, static_cast<std::int64_t>(face_index + 1) << kFaceIdShift,
                      on_surface);
  out.chart = std::move(chart);
  return out;
}

absl::StatusOr<FaceResult> mesh_face(const PreparedSurface& prepared, int face_index, const CancelToken* cancel) {
  const auto start = std::chrono::steady_clock::now();
  BICAMERAL_ASSIGN_OR_RETURN(MeshedFace meshed, mesh_face_only(prepared, face_index, cancel));
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  FaceResult result;
  result.mesh = std::move(meshed.mesh);
  measure_into(prepared, face_index, *meshed.chart, result, cancel);
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  BICAMERAL_RETURN_IF_ERROR(check_face_result(prepared, {face_index}, result));
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace bicameral
