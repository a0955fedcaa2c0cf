// File: face_checks.cpp
#include "core/pipeline/face_checks.h"

#include <cmath>
#include <limits>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/str_format.h"
#include "core/quality/quad_metrics.h"
#include "core/quality/triangle_metrics.h"

namespace bicameral {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

double angle_deg(const Vec3& at, const Vec3& a, const Vec3& b) {
  const Vec3 u = a - at, w = b - at;
  return std::atan2(u.cross(w).norm(), u.dot(w)) * kRadToDeg;
}

// The smallest angle of element e (0 when degenerate).
double element_min_angle(const FaceMesh& m, std::size_t e) {
  const int k = m.nodes_per_element();
  const auto node = [&](int i) -> const Vec3& { return m.nodes[m.elements[k * e + i]]; };
  if (k == 3) return triangle_metrics(node(0), node(1), node(2), Vec3::Zero()).min_angle_deg;
  return quad_metrics({node(0), node(1), node(2), node(3)}, Vec3::Zero()).min_angle_deg;
}

absl::Status thin_elements(const FaceMesh& m) {
  std::size_t thin = 0, worst = 0;
  double worst_angle = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    const double a = element_min_angle(m, e);
    if (!(a >= kMinElementAngleDeg)) ++thin;
    if (!(a >= worst_angle)) worst_angle = a, worst = e;
  }
  if (thin == 0) return absl::OkStatus();
  Vec3 centre = Vec3::Zero();
  const int k = m.nodes_per_element();
  for (int i = 0; i < k; ++i) centre += m.nodes[m.elements[k * worst + i]] / k;
  return absl::FailedPreconditionError(absl::StrFormat(
      "face %d: the mesh has %d elements under %g degrees, the thinnest %.3g degrees at (%g, %g, %g): the face is "
      "narrower there than the requested size allows, or its input is out of place; ask for a smaller size there "
      "(a local control) or check the input",
      m.face_id, thin, kMinElementAngleDeg, std::isfinite(worst_angle) ? worst_angle : 0.0, centre.x(), centre.y(),
      centre.z()));
}

}  // namespace

absl::Status check_face_corners(const Surface& surface, const Topology& topology, const std::vector<int>& faces) {
  for (int f : faces) {
    const TopoFace& face = topology.faces[f];
    absl::flat_hash_map<int, double> corner;  // boundary node -> the face's angle there
    for (const FaceLoop& loop : face.loops)
      for (const EdgeUse& use : loop.uses)
        for (int node : topology.edges[use.edge].nodes) corner[node] = 0.0;
    for (int t : face.triangles) {
      const auto& tri = surface.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const auto it = corner.find(tri[k]);
        if (it == corner.end()) continue;
        it->second += angle_deg(surface.nodes[tri[k]], surface.nodes[tri[(k + 1) % 3]], surface.nodes[tri[(k + 2) % 3]]);
      }
    }
    int sharpest = -1;
    for (const auto& [node, angle] : corner)
      if (angle < kMinElementAngleDeg && (sharpest < 0 || angle < corner[sharpest])) sharpest = node;
    if (sharpest < 0) continue;
    const Vec3& p = surface.nodes[sharpest];
    return absl::FailedPreconditionError(absl::StrFormat(
        "face %d: its boundary has a corner of %.3g degrees at input node %d (%g, %g, %g); under %g degrees a "
        "corner leaves the elements there as thin as itself: check the input there (a node out of place?)",
        face.id, corner[sharpest], sharpest, p.x(), p.y(), p.z(), kMinElementAngleDeg));
  }
  return absl::OkStatus();
}

std::uint64_t face_element_bound(const PreparedSurface& prepared, int face_index) {
  const TopoFace& face = prepared.topology.faces[face_index];
  const double e = static_cast<double>(estimate_elements(prepared.surface, prepared.topology, {face_index},
                                                         prepared.sizing, prepared.virtual_geometry,
                                                         prepared.geometric_sizes.get(), /*count_coarsening=*/false));
  double boundary = 0;
  for (const FaceLoop& loop : face.loops)
    for (const EdgeUse& use : loop.uses) boundary += prepared.boundary.edges[use.edge].node_ids.size() - 1.0;
  const double holes = face.loops.empty() ? 0.0 : face.loops.size() - 1.0;
  const double bound = 4 * (2 * e + boundary + 2 * holes);
  return bound > 1e18 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(std::ceil(bound));
}

absl::Status check_face_result(const PreparedSurface& prepared, const std::vector<int>& faces,
                               const FaceResult& result) {
  const int id = result.mesh.face_id;
  const QualityStats& q = result.quality;
  if (q.inverted > 0)
    return absl::InternalError(absl::StrFormat(
        "face %d: %d of its %d elements are inverted (a mesher bug: please report the request)", id, q.inverted,
        q.elements));
  const bool quads = result.mesh.element_type == ElementType::kQuad;
  const MetricSummary& angles = quads ? q.quad.min_angle_deg : q.triangle.min_angle_deg;
  if (q.degenerate > 0 || (angles.count > 0 && angles.min < kMinElementAngleDeg))
    return thin_elements(result.mesh);
  std::uint64_t bound = 0;
  for (int f : faces) {
    const std::uint64_t b = face_element_bound(prepared, f);
    bound = b > std::numeric_limits<std::uint64_t>::max() - bound ? std::numeric_limits<std::uint64_t>::max() : bound + b;
  }
  // A chart that scales lengths unevenly grades the residual sizes in its own
  // units: up to that scale finer on the surface than the size field asks
  // (a long tube's annulus), a usable mesh, not a runaway one.
  if (result.curved && result.fidelity.max_area_distortion > 1) {
    const double widened = static_cast<double>(bound) * std::sqrt(result.fidelity.max_area_distortion);
    bound = widened > 1e18 ? std::numeric_limits<std::uint64_t>::max() : static_cast<std::uint64_t>(widened);
  }
  if (result.mesh.element_count() > bound)
    return absl::InternalError(absl::StrFormat(
        "face %d: the mesh has %d elements, more than %d, the most a mesh that follows its size field can have "
        "(a mesher bug: please report the request)",
        id, result.mesh.element_count(), bound));
  return absl::OkStatus();
}

}  // namespace bicameral
