// File: mesh_group.cpp
// A group's pieces meshed with mesh_face_only, sewn, the cut nodes smoothed
// across the cuts, split by CAD face id and measured against the group's
// input triangles.
#include "core/pipeline/mesh_group.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "absl/container/flat_hash_set.h"
#include "absl/strings/str_format.h"
#include "core/flatten/smooth_surface.h"
#include "core/flatten/triangle_grid3.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/face_checks.h"
#include "core/pipeline/sew_pieces.h"
#include "core/pipeline/smooth_seams.h"
#include "core/quality/measure_quality.h"

namespace bicameral {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

bool single(const FaceGroup& group) { return group.faces.size() == 1 && group.face_ids.size() == 1; }

// The group's input triangles, for normals, projection and face ids.
struct GroupSurface {
  std::vector<int> triangles;  // indices into the surface's triangles, increasing
  std::unique_ptr<TriangleGrid3> grid;
  std::vector<Vec3> normals;  // of each triangle
  std::vector<int> face_ids;  // CAD face id of each triangle
  std::vector<SharpCorner> corners;  // of the group's faces

  int face_at(const Vec3& p) const {
    const int t = grid->nearest(p).triangle;
    return t < 0 ? -1 : face_ids[t];
  }
  // The geometric size (curvature, proximity) at the input point nearest p,
  // from its triangle's nodes, and the grading towards the group's sharp
  // corners; infinite without geometric sizes.
  double geometric_size_at(const PreparedSurface& prepared, const Vec3& p) const {
    if (!prepared.geometric_sizes) return std::numeric_limits<double>::infinity();
    const TriangleGrid3::Hit hit = grid->nearest(p);
    if (hit.triangle < 0) return std::numeric_limits<double>::infinity();
    const auto& tri = prepared.surface.triangles[triangles[hit.triangle]];
    const std::vector<double>& h = prepared.geometric_sizes->node_size;
    return std::min(hit.closest.barycentric.x() * h[tri[0]] + hit.closest.barycentric.y() * h[tri[1]] +
                        hit.closest.barycentric.z() * h[tri[2]],
                    corner_size_at(corners, prepared.surface, p));
  }
};

GroupSurface group_surface(const PreparedSurface& prepared, const FaceGroup& group) {
  const Surface& s = prepared.surface;
  GroupSurface out;
  for (int f : group.faces) {
    const auto& t = prepared.topology.faces[f].triangles;
    out.triangles.insert(out.triangles.end(), t.begin(), t.end());
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  if (prepared.geometric_sizes)
    for (int f : group.faces) {
      const std::vector<SharpCorner> corners = face_corners(prepared.geometric_sizes->corners, f);
      out.corners.insert(out.corners.end(), corners.begin(), corners.end());
    }
  std::vector<int> nodes;
  for (int t : out.triangles) nodes.insert(nodes.end(), s.triangles[t].begin(), s.triangles[t].end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::vector<Vec3> points;
  for (int n : nodes) points.push_back(s.nodes[n]);
  std::vector<std::array<int, 3>> local;
  for (int t : out.triangles) {
    std::array<int, 3> tri;
    for (int k = 0; k < 3; ++k)
      tri[k] = static_cast<int>(std::lower_bound(nodes.begin(), nodes.end(), s.triangles[t][k]) - nodes.begin());
    local.push_back(tri);
    const Vec3 &a = s.nodes[s.triangles[t][0]], &b = s.nodes[s.triangles[t][1]], &c = s.nodes[s.triangles[t][2]];
    out.normals.push_back((b - a).cross(c - a).normalized());
    out.face_ids.push_back(prepared.topology.triangle_face_id[t]);
  }
  out.grid = std::make_unique<TriangleGrid3>(std::move(points), std::move(local));
  return out;
}

// Quality against the size field and, when any of its charts is curved,
// fidelity against the group's input: the face's own input nodes are
// measured, except those it shares with another face of the group (on an
// edge a merge removed, where the mesh no longer follows the input).
// Quality is against the size the faces were meshed for: the request's
// field with the geometric sizes underneath, as measure_into has it.
FaceResult measure_output_face(const PreparedSurface& prepared, const FaceGroup& group, const GroupSurface& gs,
                               const std::vector<const FaceChart*>& charts, FaceMesh mesh,
                               const CancelToken* cancel) {
  const Surface& s = prepared.surface;
  const Topology& topo = prepared.topology;
  const int id = mesh.face_id;
  FaceResult result;
  result.mesh = std::move(mesh);
  result.shares_interior_nodes = group.face_ids.size() > 1;
  const SizeField3& target = prepared.target_size_field();
  result.quality = measure_quality(
      result.mesh, [&](const Vec3& p) { return std::min(target.size_at(p), gs.geometric_size_at(prepared, p)); },
      [&](const Vec3& p) {
        const int t = gs.grid->nearest(p).triangle;
        return t < 0 ? Vec3::UnitZ() : gs.normals[t];
      },
      cancel);
  if (cancel != nullptr && !cancel->check().ok()) return result;
  std::vector<std::vector<int>> own(group.faces.size());
  std::vector<int> face_triangles;
  for (std::size_t i = 0; i < group.faces.size(); ++i)
    for (int t : topo.faces[group.faces[i]].triangles)
      if (topo.triangle_face_id[t] == id) own[i].push_back(t), face_triangles.push_back(t);
  std::vector<ChartPart> parts;
  for (std::size_t i = 0; i < group.faces.size(); ++i)
    if (!own[i].empty()) {
      result.curved = result.curved || !charts[i]->planar();
      parts.push_back({charts[i], &own[i]});
    }
  if (!result.curved) return result;
  std::sort(face_triangles.begin(), face_triangles.end());
  absl::flat_hash_set<int> others;
  for (int t : gs.triangles)
    if (topo.triangle_face_id[t] != id) others.insert(s.triangles[t].begin(), s.triangles[t].end());
  std::vector<int> measured;
  for (int t : face_triangles)
    for (int n : s.triangles[t])
      if (!others.contains(n)) measured.push_back(n);
  std::sort(measured.begin(), measured.end());
  measured.erase(std::unique(measured.begin(), measured.end()), measured.end());
  result.fidelity = measure_fidelity(s, face_triangles, gs.triangles, measured, result.mesh, parts, cancel);
  return result;
}

// The ids of the group's boundary nodes on seams (cuts) or on real edges.
absl::flat_hash_set<std::int64_t> edge_node_ids(const PreparedSurface& prepared, const FaceGroup& group, bool seams) {
  absl::flat_hash_set<std::int64_t> out;
  for (int f : group.faces)
    for (const FaceLoop& loop : prepared.topology.faces[f].loops)
      for (const EdgeUse& use : loop.uses)
        if (prepared.topology.edges[use.edge].seam == seams) {
          const auto& ids = prepared.boundary.edges[use.edge].node_ids;
          out.insert(ids.begin(), ids.end());
        }
  return out;
}

// Per node of the sewn mesh: on a cut (only on seam edges), and free to move
// (those and their neighbours off the boundary, outside chambers).
void seam_nodes(const PreparedSurface& prepared, const FaceGroup& group, const FaceMesh& mesh,
                std::vector<char>& seam, std::vector<char>& movable) {
  const absl::flat_hash_set<std::int64_t> on_seam = edge_node_ids(prepared, group, true);
  const absl::flat_hash_set<std::int64_t> on_edge = edge_node_ids(prepared, group, false);
  seam.assign(mesh.nodes.size(), 0);
  movable.assign(mesh.nodes.size(), 0);
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    seam[n] = on_seam.contains(mesh.node_ids[n]) && !on_edge.contains(mesh.node_ids[n]);
  const int k = mesh.nodes_per_element();
  std::vector<char> in_chamber(mesh.nodes.size(), 0);
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    bool at_seam = false;
    for (int i = 0; i < k; ++i) at_seam = at_seam || seam[mesh.elements[e * k + i]];
    for (int i = 0; i < k; ++i) {
      const int n = mesh.elements[e * k + i];
      if (mesh.zones[e] != Zone::kResidual) in_chamber[n] = 1;
      if (at_seam && (seam[n] || mesh.node_ids[n] >= prepared.boundary.node_count)) movable[n] = 1;
    }
  }
  for (std::size_t n = 0; n < movable.size(); ++n) movable[n] = movable[n] && !in_chamber[n];
}

// A cut closed face (one CAD face, its pieces joined by seams only): its
// pieces were meshed on the input's facets, since each piece's chart sees
// its own corner normals at the cut; the sewn mesh goes onto the smooth
// surface with the corner normals of the whole face (smooth_surface.h), so
// nothing shows where the cut was. Groups joined by creases or merged
// faces keep the facets: one set of normals would round what they keep.
bool lifts_whole(const Topology& topo, const FaceGroup& group) {
  if (group.face_ids.size() != 1) return false;
  for (int f : group.faces)
    for (const FaceLoop& loop : topo.faces[f].loops)
      for (const EdgeUse& use : loop.uses)
        if (topo.edges[use.edge].faces.size() > 1 && !topo.edges[use.edge].seam) return false;
  return true;
}

void lift_onto_surface(const PreparedSurface& prepared, const FaceGroup& group, const GroupSurface& gs,
                       FaceMesh& mesh) {
  // Nodes of real edges keep their curve points.
  const absl::flat_hash_set<std::int64_t> on_curve = edge_node_ids(prepared, group, false);
  const std::vector<Vec3> normals = corner_normals(gs.grid->points(), gs.grid->triangles());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    if (on_curve.contains(mesh.node_ids[n])) continue;
    const TriangleGrid3::Hit hit = gs.grid->nearest(mesh.nodes[n]);
    if (hit.triangle < 0) continue;
    mesh.nodes[n] = smooth_point(gs.grid->points(), normals, gs.grid->triangles()[hit.triangle], hit.closest.barycentric);
  }
}

std::vector<int> wanted_ids(const PreparedSurface& prepared, const FaceGroup& group) {
  std::vector<int> out;
  for (int id : group.face_ids)
    if (std::binary_search(prepared.face_ids_to_mesh.begin(), prepared.face_ids_to_mesh.end(), id)) out.push_back(id);
  return out;
}

}  // namespace

absl::StatusOr<std::vector<FaceResult>> mesh_group(const PreparedSurface& prepared, int group_index,
                                                   const CancelToken* cancel) {
  const FaceGroup& group = prepared.topology.groups.at(group_index);
  std::vector<FaceResult> out;
  if (single(group)) {
    BICAMERAL_ASSIGN_OR_RETURN(FaceResult face, mesh_face(prepared, group.faces[0], cancel));
    out.push_back(std::move(face));
    return out;
  }
  const auto start = std::chrono::steady_clock::now();
  std::vector<FaceMesh> pieces;
  std::vector<std::unique_ptr<FaceChart>> owned;
  std::vector<const FaceChart*> charts;
  for (int f : group.faces) {
    BICAMERAL_ASSIGN_OR_RETURN(MeshedFace piece, mesh_face_only(prepared, f, cancel));
    pieces.push_back(std::move(piece.mesh));
    charts.push_back(piece.chart.get());
    owned.push_back(std::move(piece.chart));
  }
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  const GroupSurface gs = group_surface(prepared, group);
  FaceMesh sewn = sew_meshes(pieces, group.face_ids.front());
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  std::vector<char> seam, movable;
  seam_nodes(prepared, group, sewn, seam, movable);
  if (prepared.options.smoothing && std::find(seam.begin(), seam.end(), 1) != seam.end())
    BICAMERAL_RETURN_IF_ERROR(smooth_seams(sewn, movable, seam, SeamSurface{gs.grid.get(), &gs.normals}, cancel));
  if (lifts_whole(prepared.topology, group)) lift_onto_surface(prepared, group, gs, sewn);
  const std::vector<int> ids = wanted_ids(prepared, group);
  std::vector<FaceMesh> faces;
  if (group.face_ids.size() == 1) {
    faces.push_back(std::move(sewn));
  } else {
    faces = split_by_face(sewn, ids, [&](const Vec3& p) { return gs.face_at(p); });
  }
  BICAMERAL_RETURN_IF_ERROR(poll(cancel));
  for (FaceMesh& face : faces) {
    out.push_back(measure_output_face(prepared, group, gs, charts, std::move(face), cancel));
    BICAMERAL_RETURN_IF_ERROR(poll(cancel));
    BICAMERAL_RETURN_IF_ERROR(check_face_result(prepared, group.faces, out.back()));
  }
  const double seconds = seconds_since(start);
  for (FaceResult& face : out) face.seconds = seconds;
  return out;
}

absl::StatusOr<FaceResult> measure_face(const PreparedSurface& prepared, FaceMesh mesh) {
  const auto start = std::chrono::steady_clock::now();
  const int g = group_of_face_id(prepared, mesh.face_id);
  if (g < 0) return absl::InvalidArgumentError(absl::StrFormat("face %d: the surface has no such face", mesh.face_id));
  const FaceGroup& group = prepared.topology.groups[g];
  std::vector<std::unique_ptr<FaceChart>> owned;
  std::vector<const FaceChart*> charts;
  for (int f : group.faces) {
    BICAMERAL_ASSIGN_OR_RETURN(std::unique_ptr<FaceChart> chart, chart_face(prepared.surface, prepared.topology.faces[f]));
    charts.push_back(chart.get());
    owned.push_back(std::move(chart));
  }
  FaceResult result;
  if (single(group)) {
    result.mesh = std::move(mesh);
    measure_into(prepared, group.faces[0], *charts[0], result);
  } else {
    result = measure_output_face(prepared, group, group_surface(prepared, group), charts, std::move(mesh), nullptr);
  }
  result.seconds = seconds_since(start);
  return result;
}

}  // namespace bicameral
