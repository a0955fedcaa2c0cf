// File: prepare_surface.cpp
// The whole-surface stages, in order: validate → topology → edge sizes →
// edge discretization. Per-face work starts only after all of them passed.
#include "core/pipeline/prepare_surface.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "absl/strings/str_format.h"
#include "core/boundary/build_virtual_geometry.h"
#include "core/boundary/discretize_boundary.h"
#include "core/boundary/edge_polylines.h"
#include "core/boundary/given_boundary.h"
#include "core/mesh/status_macros.h"
#include "core/sizing/chamber_layers.h"
#include "core/validate/validate_sizing.h"
#include "core/validate/validate_surface.h"

namespace bicameral {
namespace {

// Options this version accepts but does not build are refused, never ignored.
// Chambers (core/chamber) build every layer function, both triangle shapes,
// circle and square zones and the lattice direction; quad faces are the
// triangle mesh at twice the size split into quads (core/residual), chambers
// included, graded quad chambers as polar rings (chamber_layers.h). Still
// refused: quad transition layers (rows of quads beyond R need a paving
// front, not a split); graded right-triangle chambers in triangle faces;
// graded quad chambers in a square zone, at an edge-based source, or with
// layers that polar rings do not fit (a ramp to a large R); and layer
// functions of edge-based chambers: their layers start from the boundary
// nodes, which the edge size law spaces at s_l (or g) and which the
// neighbour face shares, so layers at other radii would need the boundary
// discretization itself to place nodes at those radii.
absl::Status check_implemented(const SizingRequest& sizing) {
  for (std::size_t i = 0; i < sizing.local_controls.size(); ++i) {
    const LocalControl& c = sizing.local_controls[i];
    const std::string path = absl::StrFormat("sizing.local_controls[%d]", i);
    if (c.transition_layers != 1)
      return absl::UnimplementedError(
          absl::StrFormat("%s.transition_layers is not implemented yet (quad transition rows beyond R)", path));
    // Right-triangle lattices (every quad chamber, and triangle chambers on
    // request) are evenly spaced: R / layer_count, or s_l.
    const bool graded = graded_layers(c.layer_function, c.chamber_end_size);
    const bool quads = sizing.element_type == ElementType::kQuad;
    if (graded && !quads && c.triangle_shape == TriangleShape::kRight)
      return absl::UnimplementedError(absl::StrFormat(
          "%s.layers / size_function: graded layers are built for equilateral triangle chambers and quad "
          "chambers, not yet for right-triangle chambers (their lattice is evenly spaced: use layers.count)",
          path));
    if (graded && quads) {
      if (c.kind != SourceKind::kFacePoint || c.shape == ChamberShape::kSquare)
        return absl::UnimplementedError(absl::StrFormat(
            "%s.layers / size_function: graded quad chambers are built about face points in a circle zone only "
            "(polar rings), not yet at vertex or edge sources or in a square zone",
            path));
      auto layers = control_layers(c, sizing.element_type);
      if (!layers.ok())
        return absl::Status(layers.status().code(), absl::StrFormat("%s.layers: %s", path, layers.status().message()));
      if (absl::Status fit = check_polar_quad_fit(*layers); !fit.ok())
        return absl::UnimplementedError(absl::StrFormat("%s.layers / size_function: %s", path, fit.message()));
      continue;  // graded: its layer count is the layer function's, not the even count below
    }
    if (sizing.element_type == ElementType::kQuad && c.layer_count % 2 != 0)
      return absl::UnimplementedError(absl::StrFormat(
          "%s.layers.count = %d: quad chambers take an even layer count (each triangle layer of the lattice "
          "splits into two rings of quads)",
          path, c.layer_count));
    const bool layered = c.layer_function != LayerFunction::kConstant || c.layer_count != 0;
    if (layered && c.kind != SourceKind::kFacePoint)
      return absl::UnimplementedError(absl::StrFormat(
          "%s.layers is not implemented for vertex and edge sources yet: their layers start from the boundary "
          "nodes, which follow the edge size law (s_l or the size function); use a face source, or "
          "size_function for a graded chamber",
          path));
  }
  return absl::OkStatus();
}

double groups_area(const Surface& s, const Topology& topology, const std::vector<int>& groups) {
  double area = 0;
  for (int g : groups)
    for (int f : topology.groups[g].faces) area += face_area(s, topology.faces[f]);
  return area;
}

// Elements of the ideal shape that tile the faces at the requested sizes:
// area / element area at s_g, plus, around each source, the extra elements
// of its refined (or fewer of its coarsened) zone, ∫ 2πr (1/h(r)² − 1/s_g²) dr
// (every source's, even for a face job of a few faces: an upper bound).
std::uint64_t estimate_elements(double area, const SizingRequest& sizing, const VirtualGeometry& vg) {
  const double shape = sizing.element_type == ElementType::kQuad ? 1.0 : std::sqrt(3.0) / 4.0;
  const double h = sizing.global_size;
  double estimate = area / (shape * h * h);
  constexpr int kSamples = 256;
  for (const EdgeSizeLaw& law : vg.laws) {
    const double reach = law.reaches_global_at();
    const double dr = reach / kSamples;
    for (int i = 0; i < kSamples; ++i) {
      const double r = (i + 0.5) * dr, size = law.size_at(r);
      estimate += 2 * M_PI * r * dr * (1 / (size * size) - 1 / (h * h)) / shape;
    }
  }
  estimate = std::max(estimate, 1.0);
  return estimate > 1e18 ? std::uint64_t{1000000000000000000} : static_cast<std::uint64_t>(std::ceil(estimate));
}

// The faces a face job names, checked against the surface's face ids.
absl::Status check_job_faces(const std::vector<std::pair<int, int>>& group_of_id, const FaceJob& job) {
  if (job.face_ids.empty()) return absl::InvalidArgumentError("face_job.face_ids is empty: name the faces to mesh");
  std::vector<bool> taken(group_of_id.size(), false);
  for (std::size_t k = 0; k < job.face_ids.size(); ++k) {
    const auto it = std::lower_bound(group_of_id.begin(), group_of_id.end(), std::make_pair(job.face_ids[k], -1));
    if (it == group_of_id.end() || it->first != job.face_ids[k])
      return absl::InvalidArgumentError(
          absl::StrFormat("face_job.face_ids[%d] = %d: the surface has no such face", k, job.face_ids[k]));
    const std::size_t i = static_cast<std::size_t>(it - group_of_id.begin());
    if (taken[i])
      return absl::InvalidArgumentError(
          absl::StrFormat("face_job.face_ids[%d] = %d: the face is named twice", k, job.face_ids[k]));
    taken[i] = true;
  }
  return absl::OkStatus();
}

std::vector<std::pair<int, int>> index_face_ids(const Topology& topo) {
  std::vector<std::pair<int, int>> out;
  for (std::size_t g = 0; g < topo.groups.size(); ++g)
    for (int id : topo.groups[g].face_ids) out.emplace_back(id, static_cast<int>(g));
  std::sort(out.begin(), out.end());
  return out;
}

// The face ids and groups a request meshes: all, or a face job's (its
// faces' groups, and only its faces as output).
void choose_faces(const FaceJob* job, bool discretize_only, PreparedSurface& p) {
  if (job) {
    p.face_ids_to_mesh = job->face_ids;
  } else if (!discretize_only) {
    for (const auto& [id, g] : p.group_of_face_id) p.face_ids_to_mesh.push_back(id);
  }
  std::sort(p.face_ids_to_mesh.begin(), p.face_ids_to_mesh.end());
  for (int id : p.face_ids_to_mesh) p.groups_to_mesh.push_back(group_of_face_id(p, id));
  std::sort(p.groups_to_mesh.begin(), p.groups_to_mesh.end());
  p.groups_to_mesh.erase(std::unique(p.groups_to_mesh.begin(), p.groups_to_mesh.end()), p.groups_to_mesh.end());
}

}  // namespace

int group_of_face_id(const PreparedSurface& prepared, int face_id) {
  const auto& ids = prepared.group_of_face_id;
  const auto it = std::lower_bound(ids.begin(), ids.end(), std::make_pair(face_id, -1));
  return it != ids.end() && it->first == face_id ? it->second : -1;
}

double face_area(const Surface& surface, const TopoFace& face) {
  double area = 0;
  for (int i : face.triangles) {
    const auto& t = surface.triangles[i];
    area += 0.5 * (surface.nodes[t[1]] - surface.nodes[t[0]]).cross(surface.nodes[t[2]] - surface.nodes[t[0]]).norm();
  }
  return area;
}

absl::StatusOr<std::shared_ptr<const PreparedSurface>> prepare_surface(Surface surface, SizingRequest sizing,
                                                                      MeshOptions options,
                                                                      const PipelineLimits& limits,
                                                                      const CancelToken* cancel, const FaceJob* job) {
  SurfaceLimits surface_limits;
  surface_limits.max_triangles = limits.max_input_triangles;
  BICAMERAL_RETURN_IF_ERROR(validate_surface(surface, surface_limits));
  BICAMERAL_RETURN_IF_ERROR(validate_sizing(sizing));
  BICAMERAL_RETURN_IF_ERROR(check_implemented(sizing));

  auto prepared = std::make_shared<PreparedSurface>();
  TopologyOptions topology_options;
  topology_options.feature_angle_deg = options.feature_angle_deg;
  topology_options.small_feature_tolerance = sizing.small_feature_tolerance;
  for (const LocalControl& c : sizing.local_controls)
    topology_options.cut_clearance.push_back({c.location, c.radius + c.local_size});
  BICAMERAL_ASSIGN_OR_RETURN(prepared->topology, build_cut_topology(&surface, topology_options));
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());

  BICAMERAL_ASSIGN_OR_RETURN(const std::vector<Polyline3> lines, edge_polylines(surface, prepared->topology));
  BICAMERAL_ASSIGN_OR_RETURN(prepared->virtual_geometry,
                             build_virtual_geometry(surface, prepared->topology, lines, sizing));
  const VirtualGeometry& vg = prepared->virtual_geometry;
  std::vector<Vec3> source_positions;
  for (const SourcePoint& src : vg.sources) source_positions.push_back(src.position);
  prepared->size_field = std::make_shared<SourceSizeField>(vg.laws, source_positions, sizing.global_size);
  BICAMERAL_ASSIGN_OR_RETURN(prepared->chamber_size_field,
                             ChamberSizeField::create(sizing, vg.laws, source_positions));

  prepared->group_of_face_id = index_face_ids(prepared->topology);
  if (job) BICAMERAL_RETURN_IF_ERROR(check_job_faces(prepared->group_of_face_id, *job));
  choose_faces(job, options.discretize_only, *prepared);
  std::vector<int> all_groups(prepared->topology.groups.size());
  std::iota(all_groups.begin(), all_groups.end(), 0);
  // discretize_only estimates what meshing every face would make.
  prepared->estimated_elements = estimate_elements(
      groups_area(surface, prepared->topology, options.discretize_only ? all_groups : prepared->groups_to_mesh),
      sizing, vg);
  const std::uint64_t budget = options.element_budget > 0
                                   ? std::min<std::uint64_t>(options.element_budget, limits.max_output_elements)
                                   : limits.max_output_elements;
  if (prepared->estimated_elements > budget)
    return absl::ResourceExhaustedError(absl::StrFormat(
        "the request would make about %d elements, over the budget of %d (options.element_budget or the "
        "server's limit); raise sizing.global_size",
        prepared->estimated_elements, budget));

  DiscretizeOptions discretize;
  discretize.even_segments = sizing.element_type == ElementType::kQuad;
  if (job) {
    std::vector<std::vector<double>> cuts;
    for (std::size_t e = 0; e < lines.size(); ++e) cuts.push_back(sub_edge_cuts(lines[e].length(), vg.profiles[e]));
    BICAMERAL_RETURN_IF_ERROR(check_given_boundary(job->boundary, surface, prepared->topology, lines, cuts,
                                                   discretize.even_segments, "face_job"));
    prepared->boundary = job->boundary;
  } else {
    BICAMERAL_ASSIGN_OR_RETURN(prepared->boundary, discretize_boundary(surface, prepared->topology, lines,
                                                                       vg.profiles, discretize, cancel));
  }
  prepared->surface = std::move(surface);
  prepared->sizing = std::move(sizing);
  prepared->options = options;
  return std::shared_ptr<const PreparedSurface>(std::move(prepared));
}

}  // namespace bicameral
