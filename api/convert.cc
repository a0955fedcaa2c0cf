// File: convert.cc
#include "api/convert.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/strings/str_format.h"
#include "core/io/read_surface.h"
#include "core/pipeline/face_fingerprint.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

absl::Status bad(const std::string& message) { return absl::InvalidArgumentError(message); }

Vec3 vec_from_proto(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

absl::StatusOr<SourceKind> source_kind(v1::SourceKind k, const std::string& field) {
  switch (k) {
    case v1::SOURCE_KIND_FACE_VERTEX: return SourceKind::kFaceVertex;
    case v1::SOURCE_KIND_EDGE_POINT: return SourceKind::kEdgePoint;
    case v1::SOURCE_KIND_FACE_POINT: return SourceKind::kFacePoint;
    default: return bad(absl::StrFormat("%s must be FACE_VERTEX, EDGE_POINT or FACE_POINT (got %d)", field, k));
  }
}

absl::StatusOr<ChamberShape> chamber_shape(v1::ChamberShape s, const std::string& field) {
  switch (s) {
    case v1::CHAMBER_SHAPE_DEFAULT: return ChamberShape::kDefault;
    case v1::CHAMBER_SHAPE_CIRCLE: return ChamberShape::kCircle;
    case v1::CHAMBER_SHAPE_SQUARE: return ChamberShape::kSquare;
    default: return bad(absl::StrFormat("%s has an unknown value %d", field, s));
  }
}

absl::StatusOr<LayerFunction> layer_function(v1::LayerFunction f, const std::string& field) {
  switch (f) {
    case v1::LAYER_FUNCTION_CONSTANT: return LayerFunction::kConstant;
    case v1::LAYER_FUNCTION_RAMP: return LayerFunction::kRamp;
    case v1::LAYER_FUNCTION_SINUSOIDAL: return LayerFunction::kSinusoidal;
    case v1::LAYER_FUNCTION_PARABOLIC: return LayerFunction::kParabolic;
    case v1::LAYER_FUNCTION_FIBONACCI: return LayerFunction::kFibonacci;
    case v1::LAYER_FUNCTION_EXPLICIT: return LayerFunction::kExplicit;
    default: return bad(absl::StrFormat("%s has an unknown value %d", field, f));
  }
}

absl::StatusOr<LocalControl> control_from_proto(const v1::LocalControl& in, const std::string& path) {
  LocalControl c;
  auto kind = source_kind(in.kind(), path + ".kind");
  if (!kind.ok()) return kind.status();
  c.kind = *kind;
  c.location = vec_from_proto(in.location());
  c.topology_ref = in.topology_ref();
  c.local_size = in.local_size();
  c.radius = in.radius();
  auto shape = chamber_shape(in.shape(), path + ".shape");
  if (!shape.ok()) return shape.status();
  c.shape = *shape;
  c.direction = vec_from_proto(in.direction());
  switch (in.size_function().kind()) {
    case v1::ChamberSizeFunction::KIND_CONSTANT: break;
    case v1::ChamberSizeFunction::KIND_LINEAR:
      if (!(in.size_function().end_size() > 0))
        return bad(absl::StrFormat("%s.size_function.end_size must be > 0 for KIND_LINEAR (got %g)", path,
                                   in.size_function().end_size()));
      c.chamber_end_size = in.size_function().end_size();
      break;
    default: return bad(absl::StrFormat("%s.size_function.kind has an unknown value", path));
  }
  auto layers = layer_function(in.layers().function(), path + ".layers.function");
  if (!layers.ok()) return layers.status();
  c.layer_function = *layers;
  c.layer_count = static_cast<int>(in.layers().count());
  c.layer_radii.assign(in.layers().layer_radii().begin(), in.layers().layer_radii().end());
  switch (in.scheme()) {
    case v1::TRANSITION_SCHEME_STAGED: c.transition = TransitionKind::kStaged; break;
    case v1::TRANSITION_SCHEME_IMMEDIATE: c.transition = TransitionKind::kImmediate; break;
    default: return bad(absl::StrFormat("%s.scheme has an unknown value", path));
  }
  switch (in.stage_two_law()) {
    case v1::STAGE_TWO_LAW_PARABOLIC: c.stage_two = StageTwoKind::kParabolic; break;
    case v1::STAGE_TWO_LAW_LINEAR: c.stage_two = StageTwoKind::kLinear; break;
    case v1::STAGE_TWO_LAW_GEOMETRIC: c.stage_two = StageTwoKind::kGeometric; break;
    default: return bad(absl::StrFormat("%s.stage_two_law has an unknown value", path));
  }
  switch (in.triangle_shape()) {
    case v1::TRIANGLE_SHAPE_EQUILATERAL: c.triangle_shape = TriangleShape::kEquilateral; break;
    case v1::TRIANGLE_SHAPE_RIGHT: c.triangle_shape = TriangleShape::kRight; break;
    default: return bad(absl::StrFormat("%s.triangle_shape has an unknown value", path));
  }
  if (in.has_transition_layers()) {
    if (in.transition_layers() > 10)
      return bad(absl::StrFormat("%s.transition_layers must be <= 10 (got %d)", path, in.transition_layers()));
    c.transition_layers = static_cast<int>(in.transition_layers());
  }
  return c;
}

void histogram_to_proto(const Histogram& in, v1::Histogram* out) {
  out->set_lo(in.lo);
  out->set_hi(in.hi);
  for (auto c : in.counts) out->add_counts(c);
}

}  // namespace

absl::StatusOr<Surface> surface_from_proto(const v1::Surface& in) {
  if (in.has_file()) {
    if (in.coordinates_size() || in.triangles_size() || in.face_ids_size() || in.corner_nodes_size())
      return bad("surface.file and surface.coordinates / triangles / face_ids / corner_nodes are exclusive: send "
                 "the file or the arrays");
    if (in.file().format().empty())
      return bad("surface.file.format is empty: name the format (stl, obj, off, ply or msh)");
    auto read = read_surface_bytes(in.file().data(), in.file().format());
    if (!read.ok()) return bad(absl::StrFormat("surface.file: %s", read.status().message()));
    return read;
  }
  Surface s;
  if (in.coordinates_size() % 3 != 0)
    return bad(absl::StrFormat("surface.coordinates has %d values, not a multiple of 3", in.coordinates_size()));
  if (in.triangles_size() % 3 != 0)
    return bad(absl::StrFormat("surface.triangles has %d values, not a multiple of 3", in.triangles_size()));
  const int nt = in.triangles_size() / 3;
  if (in.face_ids_size() != 0 && in.face_ids_size() != nt)
    return bad(absl::StrFormat("surface.face_ids has %d values for %d triangles (give one per triangle, or none)",
                               in.face_ids_size(), nt));
  const double feature = in.feature_angle_deg();
  if (!std::isfinite(feature) || feature < 0 || feature >= 180)
    return bad(absl::StrFormat("surface.feature_angle_deg must be in [0, 180) (got %g)", feature));
  s.nodes.resize(in.coordinates_size() / 3);
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    s.nodes[i] = Vec3(in.coordinates(3 * i), in.coordinates(3 * i + 1), in.coordinates(3 * i + 2));
  s.triangles.resize(nt);
  for (int t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = in.triangles(3 * t + k);
      // Indices beyond int range cannot be valid: report them as out of range.
      s.triangles[t][k] = v > 0x7fffffffu ? -1 : static_cast<int>(v);
      if (v > 0x7fffffffu)
        return bad(absl::StrFormat("surface.triangles[%d][%d] = %u is out of range [0, %d)", t, k, v, s.nodes.size()));
    }
  s.face_ids.assign(in.face_ids().begin(), in.face_ids().end());
  for (auto c : in.corner_nodes()) {
    if (c >= s.nodes.size())
      return bad(absl::StrFormat("surface.corner_nodes value %u is out of range [0, %d)", c, s.nodes.size()));
    s.corner_hints.push_back(static_cast<int>(c));
  }
  return s;
}

void surface_to_proto(const Surface& in, v1::Surface* out) {
  out->mutable_coordinates()->Reserve(3 * static_cast<int>(in.nodes.size()));
  for (const Vec3& p : in.nodes)
    for (int k = 0; k < 3; ++k) out->add_coordinates(p[k]);
  out->mutable_triangles()->Reserve(3 * static_cast<int>(in.triangles.size()));
  for (const auto& t : in.triangles)
    for (int v : t) out->add_triangles(static_cast<std::uint32_t>(v));
  for (int f : in.face_ids) out->add_face_ids(f);
  for (int c : in.corner_hints) out->add_corner_nodes(static_cast<std::uint32_t>(c));
}

absl::StatusOr<SizingRequest> sizing_from_proto(const v1::SizingRequest& in) {
  SizingRequest s;
  s.global_size = in.global_size();
  switch (in.element_type()) {
    case v1::ELEMENT_TYPE_TRIANGLE: s.element_type = ElementType::kTriangle; break;
    case v1::ELEMENT_TYPE_QUAD: s.element_type = ElementType::kQuad; break;
    default: return bad("sizing.element_type must be ELEMENT_TYPE_TRIANGLE or ELEMENT_TYPE_QUAD");
  }
  s.beta = in.beta() == 0 ? 1.4 : in.beta();
  if (in.has_curvature_segments()) {
    if (in.curvature_segments() > 1000)
      return bad(absl::StrFormat("sizing.curvature_segments must be 0 (off) or in [3, 1000] (got %u)",
                                 in.curvature_segments()));
    s.curvature_segments = static_cast<int>(in.curvature_segments());
  }
  s.min_size = in.min_size();
  s.small_feature_tolerance = in.small_feature_tolerance();
  for (int i = 0; i < in.local_controls_size(); ++i) {
    auto c = control_from_proto(in.local_controls(i), absl::StrFormat("sizing.local_controls[%d]", i));
    if (!c.ok()) return c.status();
    s.local_controls.push_back(std::move(*c));
  }
  return s;
}

absl::StatusOr<MeshOptions> options_from_proto(const v1::MeshRequest& in) {
  MeshOptions o;
  o.smoothing = !in.options().disable_smoothing();
  o.statistics_only = in.options().statistics_only();
  o.element_budget = in.options().element_budget();
  o.feature_angle_deg = in.surface().feature_angle_deg() == 0 ? 30.0 : in.surface().feature_angle_deg();
  o.include_edge_discretization = in.options().include_edge_discretization();
  o.discretize_only = in.options().discretize_only();
  o.include_surface = in.options().include_surface();
  if (o.discretize_only && in.has_face_job())
    return absl::InvalidArgumentError("options.discretize_only with a face_job: a face job meshes its faces");
  return o;
}

absl::StatusOr<CoreRequest> request_from_proto(const v1::MeshRequest& in, const RequestLimits& limits) {
  BICAMERAL_RETURN_IF_ERROR(check_request_limits(in, limits));
  CoreRequest out;
  BICAMERAL_ASSIGN_OR_RETURN(out.surface, surface_from_proto(in.surface()));
  BICAMERAL_ASSIGN_OR_RETURN(out.sizing, sizing_from_proto(in.sizing()));
  BICAMERAL_ASSIGN_OR_RETURN(out.options, options_from_proto(in));
  if (in.has_face_job()) {
    BICAMERAL_ASSIGN_OR_RETURN(out.face_job, face_job_from_proto(in.face_job()));
  }
  return out;
}

void quality_to_proto(const QualityStats& q, v1::Quality* out) {
  out->set_elements(q.elements);
  out->set_triangles(q.triangles);
  out->set_quads(q.quads);
  out->set_inverted(q.inverted);
  out->set_degenerate(q.degenerate);
  out->set_chamber_elements(q.chamber_elements);
  out->set_residual_elements(q.elements - std::min(q.elements, q.chamber_elements));
  const bool quads = q.quads > 0 && q.triangles == 0;
  const MetricSummary& min_angle = quads ? q.quad.min_angle_deg : q.triangle.min_angle_deg;
  const MetricSummary& max_angle = quads ? q.quad.max_angle_deg : q.triangle.max_angle_deg;
  out->set_min_angle(min_angle.min);
  out->set_min_angle_p1(min_angle.p1);
  out->set_mean_min_angle(min_angle.mean);
  out->set_max_angle(max_angle.max);
  out->set_min_gamma(q.triangle.gamma.min);
  out->set_mean_gamma(q.triangle.gamma.mean);
  out->set_max_aspect_ratio(q.triangle.aspect_ratio.max);
  out->set_min_scaled_jacobian(q.quad.scaled_jacobian.min);
  out->set_mean_scaled_jacobian(q.quad.scaled_jacobian.mean);
  out->set_max_skew(q.quad.skew_deg.max);
  out->set_max_warp(q.quad.warp_deg.max);
  out->set_conformity_chamber(q.chamber.share());
  out->set_conformity_far_field(q.far_field.share());
  out->set_max_neighbor_size_ratio(q.max_neighbour_size_ratio);
  histogram_to_proto(q.triangle.min_angle_histogram, out->mutable_min_angle_histogram());
  histogram_to_proto(q.triangle.gamma_histogram, out->mutable_gamma_histogram());
  histogram_to_proto(q.quad.scaled_jacobian_histogram, out->mutable_scaled_jacobian_histogram());
}

void fidelity_to_proto(const ChartFidelity& f, v1::Fidelity* out) {
  out->set_bounding_box_diagonal(f.bounding_box_diagonal);
  out->set_max_node_distance(f.max_node_distance);
  out->set_max_node_distance_relative(f.max_node_distance_relative);
  out->set_max_vertex_distance(f.max_vertex_distance);
  out->set_max_vertex_distance_relative(f.max_vertex_distance_relative);
  out->set_chart_triangles(f.triangles);
  out->set_flipped_chart_triangles(f.flipped_triangles);
  out->set_max_angle_distortion(f.max_angle_distortion);
  out->set_mean_angle_distortion(f.mean_angle_distortion);
  out->set_max_area_distortion(f.max_area_distortion);
  out->set_mean_area_distortion(f.mean_area_distortion);
}

void face_to_proto(const FaceResult& in, bool statistics_only, v1::FaceMesh* out) {
  const FaceMesh& m = in.mesh;
  out->set_face_id(m.face_id);
  out->set_element_type(m.element_type == ElementType::kQuad ? v1::ELEMENT_TYPE_QUAD : v1::ELEMENT_TYPE_TRIANGLE);
  out->set_mesh_seconds(in.seconds);
  quality_to_proto(in.quality, out->mutable_quality());
  if (in.curved) fidelity_to_proto(in.fidelity, out->mutable_fidelity());
  if (statistics_only) return;
  out->mutable_node_ids()->Reserve(static_cast<int>(m.node_ids.size()));
  for (auto id : m.node_ids) out->add_node_ids(static_cast<std::uint64_t>(id));
  out->mutable_coordinates()->Reserve(3 * static_cast<int>(m.nodes.size()));
  for (const Vec3& p : m.nodes)
    for (int k = 0; k < 3; ++k) out->add_coordinates(p[k]);
  out->mutable_elements()->Reserve(static_cast<int>(m.elements.size()));
  for (int v : m.elements) out->add_elements(static_cast<std::uint32_t>(v));
  out->mutable_zones()->Reserve(static_cast<int>(m.zones.size()));
  for (Zone z : m.zones) out->add_zones(static_cast<std::uint32_t>(z));
}

void accepted_to_proto(const PreparedSurface& prepared, const std::string& job_id, v1::Accepted* out) {
  const Topology& topo = prepared.topology;
  out->set_job_id(job_id);
  out->set_face_count(static_cast<std::uint32_t>(prepared.group_of_face_id.size()));
  out->set_edge_count(static_cast<std::uint32_t>(topo.edges.size()));
  out->set_vertex_count(static_cast<std::uint32_t>(topo.vertices.size()));
  out->set_boundary_node_count(static_cast<std::uint64_t>(prepared.boundary.node_count));
  out->set_faces_to_mesh(static_cast<std::uint32_t>(prepared.face_ids_to_mesh.size()));
  out->set_estimated_elements(prepared.estimated_elements);
  if (prepared.options.include_surface) {
    surface_to_proto(prepared.surface, out->mutable_surface());
    auto* ids = out->mutable_surface()->mutable_face_ids();
    ids->Clear();
    for (int id : topo.triangle_face_id) ids->Add(id);
  }
  if (!prepared.options.include_edge_discretization) return;
  for (const auto& [id, digest] : face_id_fingerprints(prepared)) {
    v1::FaceFingerprint* fp = out->add_face_fingerprints();
    fp->set_face_id(id);
    fp->set_digest(digest);
  }
  for (std::size_t e = 0; e < topo.edges.size(); ++e) {
    const EdgeDiscretization& d = prepared.boundary.edges[e];
    v1::EdgeDiscretization* edge = out->add_edges();
    edge->set_edge_id(static_cast<int>(e));
    for (auto id : d.node_ids) edge->add_node_ids(static_cast<std::uint64_t>(id));
    for (double a : d.arc) edge->add_arc_lengths(a);
    for (double t : d.target) edge->add_target_sizes(t);
    for (auto n : d.virtual_vertex_nodes) edge->add_virtual_vertex_nodes(static_cast<std::uint32_t>(n));
    for (int c : prepared.virtual_geometry.edge_controls[e]) edge->add_controls(static_cast<std::uint32_t>(c));
    for (int f : topo.edges[e].faces) edge->add_face_ids(topo.faces[f].id);
    edge->set_seam(topo.edges[e].seam);
    for (const Vec3& p : d.points) edge->add_coordinates(p.x()), edge->add_coordinates(p.y()), edge->add_coordinates(p.z());
  }
}

void warning_to_proto(const RequestWarning& in, v1::Warning* out) {
  out->set_field(in.field);
  out->set_message(in.message);
}

absl::StatusOr<FaceJob> face_job_from_proto(const v1::FaceJob& in) {
  FaceJob job;
  job.face_ids.assign(in.face_ids().begin(), in.face_ids().end());
  if (in.boundary_node_count() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    return absl::InvalidArgumentError(
        absl::StrFormat("face_job.boundary_node_count = %d is out of range", in.boundary_node_count()));
  job.boundary.node_count = static_cast<std::int64_t>(in.boundary_node_count());
  job.boundary.edges.resize(static_cast<std::size_t>(in.edges_size()));
  for (int e = 0; e < in.edges_size(); ++e) {
    const v1::EdgeDiscretization& edge = in.edges(e);
    const std::string at = absl::StrFormat("face_job.edges[%d]", e);
    if (edge.edge_id() != e)
      return absl::InvalidArgumentError(absl::StrFormat("%s.edge_id = %d: edges must come in edge_id order", at,
                                                        edge.edge_id()));
    if (edge.coordinates_size() != 3 * edge.node_ids_size())
      return absl::InvalidArgumentError(absl::StrFormat("%s.coordinates has %d values, 3 per node id (%d) expected",
                                                        at, edge.coordinates_size(), 3 * edge.node_ids_size()));
    EdgeDiscretization& d = job.boundary.edges[static_cast<std::size_t>(e)];
    for (std::uint64_t id : edge.node_ids()) {
      if (id > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
        return absl::InvalidArgumentError(absl::StrFormat("%s.node_ids: %d is out of range", at, id));
      d.node_ids.push_back(static_cast<std::int64_t>(id));
    }
    for (int i = 0; i < edge.node_ids_size(); ++i)
      d.points.emplace_back(edge.coordinates(3 * i), edge.coordinates(3 * i + 1), edge.coordinates(3 * i + 2));
    d.arc.assign(edge.arc_lengths().begin(), edge.arc_lengths().end());
    d.target.assign(edge.target_sizes().begin(), edge.target_sizes().end());
    d.virtual_vertex_nodes.assign(edge.virtual_vertex_nodes().begin(), edge.virtual_vertex_nodes().end());
  }
  return job;
}

void face_job_to_proto(const v1::Accepted& accepted, const std::vector<int>& face_ids, v1::FaceJob* out) {
  out->Clear();
  for (int id : face_ids) out->add_face_ids(id);
  *out->mutable_edges() = accepted.edges();
  out->set_boundary_node_count(accepted.boundary_node_count());
}

void progress_to_proto(const PreparedSurface& prepared, std::uint64_t points, int faces_done, int faces_total,
                       v1::Progress* out) {
  out->set_faces_done(static_cast<std::uint32_t>(faces_done));
  out->set_faces_total(static_cast<std::uint32_t>(faces_total));
  // Triangles: a front point per two elements, counted three times (the
  // front, and the two smoothing calls over every node); quads are split
  // from a right-angled front with legs of 2 h and not smoothed there, a
  // point per four quads.
  const double per_element = prepared.sizing.element_type == ElementType::kQuad ? 0.25 : 1.5;
  const double expected = std::max(1.0, per_element * static_cast<double>(prepared.estimated_elements));
  out->set_fraction(faces_done >= faces_total ? 1.0 : std::min(0.99, static_cast<double>(points) / expected));
}

void summary_to_proto(const SurfaceSummary& in, const std::string& job_id, v1::Summary* out) {
  out->set_job_id(job_id);
  out->set_faces(static_cast<std::uint32_t>(in.faces));
  out->set_nodes(in.nodes);
  out->set_elements(in.elements);
  out->set_wall_seconds(in.wall_seconds);
  quality_to_proto(in.quality, out->mutable_quality());
  out->set_curved_faces(static_cast<std::uint32_t>(in.curved_faces));
  if (in.curved_faces > 0) fidelity_to_proto(in.fidelity, out->mutable_fidelity());
}

grpc::Status to_grpc_status(const absl::Status& status) {
  if (status.ok()) return grpc::Status::OK;
  return grpc::Status(static_cast<grpc::StatusCode>(status.code()), std::string(status.message()));
}

absl::Status from_grpc_status(const grpc::Status& status) {
  if (status.ok()) return absl::OkStatus();
  return absl::Status(static_cast<absl::StatusCode>(status.error_code()), status.error_message());
}

}  // namespace bicameral
