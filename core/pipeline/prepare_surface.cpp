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
#include "core/boundary/geometric_profiles.h"
#include "core/boundary/given_boundary.h"
#include "core/boundary/resolve_sources.h"
#include "core/mesh/status_macros.h"
#include "core/sizing/chamber_layers.h"
#include "core/pipeline/face_checks.h"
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
    // Transition rows about a boundary source take the boundary's next nodes
    // as their sides, spaced by the edge's law beyond R: up to beta per node,
    // one row each in a triangle face, but beta^2 per row of quad cells (two
    // nodes each), and the longer segments beyond keep the rows' boundary
    // cells out.
    if (c.transition_layers > 0 && c.kind != SourceKind::kFacePoint && sizing.element_type == ElementType::kQuad)
      return absl::UnimplementedError(absl::StrFormat(
          "%s.transition_layers: quad chambers take transition rows about face points only; at vertex and edge "
          "sources the boundary's spacing beyond R sets the transition (rows are built there in triangle faces)",
          path));
    // Graded quad chambers are polar rings, which fit layers that thicken
    // about as fast as their radius. Right triangles are the halves of
    // square cells, and a polar ring's cells are trapezoids whose halves
    // are not right triangles (angles of 70-115 degrees), so graded layers
    // of right triangles in a triangle face are refused.
    const bool graded = graded_layers(c.layer_function, c.chamber_end_size);
    const bool quads = sizing.element_type == ElementType::kQuad;
    if (graded && !quads && c.triangle_shape == TriangleShape::kRight)
      return absl::UnimplementedError(absl::StrFormat(
          "%s.layers / size_function: graded layers of right triangles cannot be laid as right triangles (the "
          "cells of graded layers are trapezoids, whose halves have angles of 70-115 degrees); use equilateral "
          "triangles for graded layers, or layers.count for an even right-triangle lattice",
          path));
    if (graded && quads) {
      if (c.transition_layers > 0)
        return absl::UnimplementedError(absl::StrFormat(
            "%s.transition_layers: a graded quad chamber's polar rings must thicken as fast as they widen, and a "
            "ring beyond R grown at most beta times the last layer would be over 2.1 times as wide as thick; "
            "its last layer is the transition",
            path));
      if (c.shape == ChamberShape::kSquare)
        return absl::UnimplementedError(absl::StrFormat(
            "%s.layers / size_function: graded quad chambers are built in a circle zone only (polar rings), not "
            "yet in a square zone",
            path));
      auto layers = control_layers(c, sizing.element_type);
      if (!layers.ok())
        return absl::Status(layers.status().code(), absl::StrFormat("%s.layers: %s", path, layers.status().message()));
      if (absl::Status fit = check_polar_quad_fit(*layers, 2 * M_PI, polar_cells_per_turn(c.kind, *layers)); !fit.ok())
        return absl::UnimplementedError(absl::StrFormat("%s.layers / size_function: %s", path, fit.message()));
      continue;  // graded: its layer count is the layer function's, not the even count below
    }
    // An odd ring count centres the cells on a face point; against the
    // boundary it would need a row of half cells (each cell splits 2 x 2).
    if (quads && c.layer_count % 2 != 0 && c.kind != SourceKind::kFacePoint)
      return absl::UnimplementedError(absl::StrFormat(
          "%s.layers.count = %d: quad chambers about a vertex or edge source take an even ring count (each cell "
          "of the lattice splits into two rings of quads, and an odd count would leave a row of half cells "
          "against the boundary); odd counts are built about face points",
          path, c.layer_count));
  }
  return absl::OkStatus();
}

double faces_area(const Surface& s, const Topology& topology, const std::vector<int>& faces) {
  double area = 0;
  for (int f : faces) area += face_area(s, topology.faces[f]);
  return area;
}

}  // namespace

std::uint64_t estimate_elements(const Surface& s, const Topology& topology, const std::vector<int>& faces,
                                const SizingRequest& sizing, const VirtualGeometry& vg, const GeometricSizes* geometric,
                                bool count_coarsening) {
  const double shape = sizing.element_type == ElementType::kQuad ? 1.0 : std::sqrt(3.0) / 4.0;
  const double h = sizing.global_size;
  double estimate = faces_area(s, topology, faces) / (shape * h * h);
  // Where the geometry asks for finer elements: each input triangle at the
  // mean of 1/h^2 over its nodes.
  if (geometric != nullptr)
    for (int f : faces)
      for (int t : topology.faces[f].triangles) {
        const auto& tri = s.triangles[t];
        double density = 0;
        for (int n : tri) density += 1 / (3 * geometric->node_size[n] * geometric->node_size[n]);
        const double area =
            0.5 * (s.nodes[tri[1]] - s.nodes[tri[0]]).cross(s.nodes[tri[2]] - s.nodes[tri[0]]).norm();
        estimate += area * (density - 1 / (h * h)) / shape;
      }
  constexpr int kSamples = 256;
  for (const EdgeSizeLaw& law : vg.laws) {
    const double reach = law.reaches_global_at();
    const double dr = reach / kSamples;
    for (int i = 0; i < kSamples; ++i) {
      const double r = (i + 0.5) * dr, size = law.size_at(r);
      const double extra = 2 * M_PI * r * dr * (1 / (size * size) - 1 / (h * h)) / shape;
      if (count_coarsening || extra > 0) estimate += extra;
    }
  }
  estimate = std::max(estimate, 1.0);
  return estimate > 1e18 ? std::uint64_t{1000000000000000000} : static_cast<std::uint64_t>(std::ceil(estimate));
}

namespace {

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

// The topology faces of some groups, increasing.
std::vector<int> faces_of_groups(const Topology& topology, const std::vector<int>& groups) {
  std::vector<int> faces;
  for (int g : groups) faces.insert(faces.end(), topology.groups[g].faces.begin(), topology.groups[g].faces.end());
  std::sort(faces.begin(), faces.end());
  return faces;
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
  BICAMERAL_RETURN_IF_ERROR(validate_surface(surface, surface_limits, cancel));
  BICAMERAL_RETURN_IF_ERROR(validate_sizing(sizing));

  auto prepared = std::make_shared<PreparedSurface>();
  TopologyOptions topology_options;
  topology_options.feature_angle_deg = options.feature_angle_deg;
  topology_options.small_feature_tolerance = sizing.small_feature_tolerance;
  for (const LocalControl& c : sizing.local_controls)
    topology_options.cut_clearance.push_back({c.location, c.radius + c.local_size});
  BICAMERAL_ASSIGN_OR_RETURN(prepared->topology, build_cut_topology(&surface, topology_options, cancel));
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());

  BICAMERAL_ASSIGN_OR_RETURN(const std::vector<Polyline3> lines, edge_polylines(surface, prepared->topology));
  // Controls a little off where they mean to be are moved there (with a
  // warning) before anything is refused or resolved.
  prepared->warnings = snap_controls(surface, prepared->topology, lines, sizing.local_controls);
  BICAMERAL_RETURN_IF_ERROR(check_implemented(sizing));
  BICAMERAL_ASSIGN_OR_RETURN(prepared->virtual_geometry,
                             build_virtual_geometry(surface, prepared->topology, lines, sizing));
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  VirtualGeometry& vg = prepared->virtual_geometry;
  GeometricSizeOptions geometric;
  geometric.curvature_segments = sizing.curvature_segments;
  geometric.min_size = sizing.min_size;
  geometric.global_size = sizing.global_size;
  geometric.beta = sizing.beta;
  geometric.feature_angle_deg = options.feature_angle_deg;
  BICAMERAL_ASSIGN_OR_RETURN(GeometricSizes geometric_sizes_,
                             geometric_sizes(surface, prepared->topology, geometric, cancel));
  if (geometric_sizes_.active) {
    add_geometric_sizes(surface, prepared->topology, geometric_sizes_, sizing.global_size, vg.profiles);
    prepared->geometric_sizes = std::make_shared<const GeometricSizes>(std::move(geometric_sizes_));
  }
  std::vector<Vec3> source_positions;
  for (const SourcePoint& src : vg.sources) source_positions.push_back(src.position);
  prepared->size_field = std::make_shared<SourceSizeField>(vg.laws, source_positions, sizing.global_size);
  BICAMERAL_ASSIGN_OR_RETURN(prepared->chamber_size_field,
                             ChamberSizeField::create(sizing, vg.laws, source_positions));

  prepared->group_of_face_id = index_face_ids(prepared->topology);
  if (job) BICAMERAL_RETURN_IF_ERROR(check_job_faces(prepared->group_of_face_id, *job));
  choose_faces(job, options.discretize_only, *prepared);
  std::vector<int> all_faces(prepared->topology.faces.size());
  std::iota(all_faces.begin(), all_faces.end(), 0);
  // discretize_only checks and estimates what meshing every face would make.
  const std::vector<int> faces =
      options.discretize_only ? all_faces : faces_of_groups(prepared->topology, prepared->groups_to_mesh);
  // A corner too sharp to mesh fails here, before any work.
  BICAMERAL_RETURN_IF_ERROR(check_face_corners(surface, prepared->topology, faces));
  if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  prepared->estimated_elements =
      estimate_elements(surface, prepared->topology, faces, sizing, vg, prepared->geometric_sizes.get());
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
  place_on_curves(prepared->topology, lines, prepared->boundary);
  prepared->surface = std::move(surface);
  prepared->sizing = std::move(sizing);
  prepared->options = options;
  return std::shared_ptr<const PreparedSurface>(std::move(prepared));
}

}  // namespace bicameral
