// File: request_limits.cc
#include "api/request_limits.h"

#include "absl/strings/str_format.h"

namespace bicameral {
namespace {

// Over a server setting: the caller may be right, this server is too small.
absl::Status over_setting(const std::string& field, std::uint64_t count, const char* what, std::uint64_t limit,
                          const char* setting) {
  return absl::ResourceExhaustedError(
      absl::StrFormat("%s holds %d %s, over the limit of %d (%s)", field, count, what, limit, setting));
}

// Over a cap of the API.
absl::Status over_cap(const std::string& field, std::uint64_t count, const char* what, std::uint64_t limit) {
  return absl::InvalidArgumentError(absl::StrFormat("%s has %d %s, over the limit of %d", field, count, what, limit));
}

absl::Status check_surface(const v1::Surface& s, const RequestLimits& limits) {
  const std::uint64_t nodes = limits.surface.max_nodes, triangles = limits.surface.max_triangles;
  if (static_cast<std::uint64_t>(s.coordinates_size()) / 3 > nodes)
    return over_setting("surface.coordinates", s.coordinates_size() / 3, "nodes", nodes, "max_nodes");
  if (static_cast<std::uint64_t>(s.triangles_size()) / 3 > triangles)
    return over_setting("surface.triangles", s.triangles_size() / 3, "triangles", triangles,
                        "the server's --max_input_triangles");
  if (static_cast<std::uint64_t>(s.face_ids_size()) > triangles)
    return over_setting("surface.face_ids", s.face_ids_size(), "entries", triangles,
                        "one per triangle, --max_input_triangles");
  if (static_cast<std::uint64_t>(s.corner_nodes_size()) > nodes)
    return over_setting("surface.corner_nodes", s.corner_nodes_size(), "entries", nodes, "one per node, max_nodes");
  if (s.file().format().size() > limits.max_format_bytes)
    return over_cap("surface.file.format", s.file().format().size(), "bytes", limits.max_format_bytes);
  return absl::OkStatus();
}

absl::Status check_sizing(const v1::SizingRequest& s, const RequestLimits& limits) {
  const SizingLimits& caps = limits.sizing;
  if (static_cast<std::size_t>(s.local_controls_size()) > caps.max_controls)
    return over_cap("sizing.local_controls", s.local_controls_size(), "entries", caps.max_controls);
  for (int i = 0; i < s.local_controls_size(); ++i) {
    const v1::LayerSpec& layers = s.local_controls(i).layers();
    const std::string path = absl::StrFormat("sizing.local_controls[%d].layers", i);
    if (static_cast<std::size_t>(layers.layer_radii_size()) > caps.max_layers)
      return over_cap(path + ".layer_radii", layers.layer_radii_size(), "entries", caps.max_layers);
    if (layers.count() > caps.max_layers)
      return over_cap(path + ".count", layers.count(), "layers", caps.max_layers);
  }
  return absl::OkStatus();
}

absl::Status check_face_job(const v1::FaceJob& job, const RequestLimits& limits) {
  const std::uint64_t triangles = limits.surface.max_triangles;
  if (static_cast<std::uint64_t>(job.face_ids_size()) > triangles)
    return over_setting("face_job.face_ids", job.face_ids_size(), "entries", triangles,
                        "a face has a triangle at least, --max_input_triangles");
  if (static_cast<std::uint64_t>(job.edges_size()) > 3 * triangles)
    return over_setting("face_job.edges", job.edges_size(), "entries", 3 * triangles,
                        "3 per input triangle, --max_input_triangles");
  std::uint64_t nodes = 0;
  for (int e = 0; e < job.edges_size(); ++e) {
    const v1::EdgeDiscretization& edge = job.edges(e);
    const std::string at = absl::StrFormat("face_job.edges[%d]", e);
    const int n = edge.node_ids_size();
    nodes += static_cast<std::uint64_t>(n);
    if (nodes > limits.max_boundary_nodes)
      return over_setting("face_job.edges[*].node_ids", nodes, "nodes in all", limits.max_boundary_nodes,
                          "3 per element of the server's --max_output_elements");
    // arc_lengths, target_sizes and coordinates must match node_ids: checked
    // with the boundary (core/boundary/given_boundary), as cheaply.
    if (edge.virtual_vertex_nodes_size() > n)
      return over_cap(at + ".virtual_vertex_nodes", edge.virtual_vertex_nodes_size(), "entries", n);
    if (static_cast<std::size_t>(edge.controls_size()) > limits.sizing.max_controls)
      return over_cap(at + ".controls", edge.controls_size(), "entries", limits.sizing.max_controls);
    if (static_cast<std::uint64_t>(edge.face_ids_size()) > triangles)
      return over_setting(at + ".face_ids", edge.face_ids_size(), "entries", triangles, "--max_input_triangles");
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status check_request_limits(const v1::MeshRequest& in, const RequestLimits& limits) {
  if (in.request_id().size() > limits.max_request_id_bytes)
    return over_cap("request_id", in.request_id().size(), "bytes", limits.max_request_id_bytes);
  if (absl::Status st = check_surface(in.surface(), limits); !st.ok()) return st;
  if (absl::Status st = check_sizing(in.sizing(), limits); !st.ok()) return st;
  return check_face_job(in.face_job(), limits);
}

}  // namespace bicameral
