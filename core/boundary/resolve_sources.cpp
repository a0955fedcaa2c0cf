// File: resolve_sources.cpp
#include "core/boundary/resolve_sources.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/geom/closest_point_on_triangle.h"

namespace bicameral {
namespace {

std::string where(const Vec3& p) { return absl::StrFormat("(%g, %g, %g)", p.x(), p.y(), p.z()); }

absl::StatusOr<SourcePoint> resolve_vertex(const Surface& s, const Topology& topo, const LocalControl& c,
                                           const std::string& path) {
  SourcePoint out;
  double best = kUnreached;
  for (std::size_t v = 0; v < topo.vertices.size(); ++v) {
    const int node = topo.vertices[v].node;
    const double d = c.topology_ref > 0 ? (node == c.topology_ref ? 0.0 : kUnreached)
                                        : (s.nodes[node] - c.location).norm();
    if (d < best) best = d, out.vertex = static_cast<int>(v);
  }
  if (c.topology_ref > 0 && out.vertex < 0)
    return absl::InvalidArgumentError(
        absl::StrFormat("%s.topology_ref = %d is not the node of a CAD vertex", path, c.topology_ref));
  if (out.vertex < 0 || best > c.local_size)
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.location %s is %g from the nearest CAD vertex, more than the tolerance (local_size %g)", path,
        where(c.location), best, c.local_size));
  out.position = s.nodes[topo.vertices[out.vertex].node];
  return out;
}

absl::StatusOr<SourcePoint> resolve_edge_point(const std::vector<Polyline3>& lines, const LocalControl& c,
                                               const std::string& path) {
  SourcePoint out;
  double best = kUnreached;
  for (std::size_t e = 0; e < lines.size(); ++e) {
    const Polyline3::Projection p = lines[e].nearest(c.location);
    if (p.distance < best) best = p.distance, out.edge = static_cast<int>(e), out.arc = p.s, out.position = p.point;
  }
  if (out.edge < 0 || best > c.local_size)
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.location %s is %g from the nearest CAD edge, more than the tolerance (local_size %g)", path,
        where(c.location), best, c.local_size));
  const double length = lines[out.edge].length();
  // A source closer to an edge end than a thousandth of its size is that vertex.
  if (std::min(out.arc, length - out.arc) < 1e-3 * c.local_size)
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.location %s lies on a CAD vertex, not inside an edge: use SOURCE_KIND_FACE_VERTEX", path,
        where(c.location)));
  return out;
}

absl::StatusOr<SourcePoint> resolve_face_point(const Surface& s, const Topology& topo,
                                               const std::vector<Polyline3>& lines, const LocalControl& c,
                                               const std::string& path) {
  SourcePoint out;
  double best = kUnreached;
  bool ref_found = false;
  // A face merged with a narrow neighbour holds both ids: either names it.
  const auto holds_id = [&](const TopoFace& face, int id) {
    if (face.id == id) return true;
    if (topo.triangle_face_id.empty()) return false;
    return std::any_of(face.triangles.begin(), face.triangles.end(),
                       [&](int t) { return topo.triangle_face_id[t] == id; });
  };
  for (std::size_t f = 0; f < topo.faces.size(); ++f) {
    if (c.topology_ref > 0 && !holds_id(topo.faces[f], c.topology_ref)) continue;
    ref_found = true;
    for (int t : topo.faces[f].triangles) {
      const auto& tri = s.triangles[t];
      const Vec3 q = closest_point_on_triangle(c.location, s.nodes[tri[0]], s.nodes[tri[1]], s.nodes[tri[2]]).point;
      const double d = (q - c.location).norm();
      if (d < best) best = d, out.face = static_cast<int>(f), out.position = q;
    }
  }
  if (c.topology_ref > 0 && !ref_found)
    return absl::InvalidArgumentError(absl::StrFormat("%s.topology_ref = %d is not a face id", path, c.topology_ref));
  if (out.face < 0 || best > c.local_size)
    return absl::InvalidArgumentError(absl::StrFormat(
        "%s.location %s is %g from the surface, more than the tolerance (local_size %g)", path, where(c.location),
        best, c.local_size));
  // Closer to the face's boundary than half its size, the source leaves no
  // room for a node between it and the boundary: the elements there would be
  // slivers (on the boundary itself, flat ones). That is an edge point.
  for (const FaceLoop& loop : topo.faces[out.face].loops)
    for (const EdgeUse& use : loop.uses) {
      const double d = lines[use.edge].nearest(out.position).distance;
      if (d < 0.5 * c.local_size)
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s.location %s is %g from the boundary of face %d, closer than half its local_size (%g): move it "
            "inside the face or use SOURCE_KIND_EDGE_POINT",
            path, where(c.location), d, topo.faces[out.face].id, c.local_size));
    }
  return out;
}

}  // namespace

absl::StatusOr<std::vector<SourcePoint>> resolve_sources(const Surface& surface, const Topology& topology,
                                                         const std::vector<Polyline3>& edge_lines,
                                                         const std::vector<LocalControl>& controls) {
  std::vector<SourcePoint> out;
  for (std::size_t i = 0; i < controls.size(); ++i) {
    const LocalControl& c = controls[i];
    const std::string path = absl::StrFormat("sizing.local_controls[%d]", i);
    absl::StatusOr<SourcePoint> source;
    switch (c.kind) {
      case SourceKind::kFaceVertex: source = resolve_vertex(surface, topology, c, path); break;
      case SourceKind::kEdgePoint: source = resolve_edge_point(edge_lines, c, path); break;
      case SourceKind::kFacePoint: source = resolve_face_point(surface, topology, edge_lines, c, path); break;
    }
    if (!source.ok()) return source.status();
    source->control = static_cast<int>(i);
    source->kind = c.kind;
    // Two face points closer than half the smaller size leave no room for a
    // node between them (the same rule as for the boundary): slivers, or,
    // at one place, two nodes on one point.
    if (c.kind == SourceKind::kFacePoint)
      for (const SourcePoint& o : out) {
        if (o.kind != SourceKind::kFacePoint || o.face != source->face) continue;
        const double d = (o.position - source->position).norm();
        const double limit = 0.5 * std::min(c.local_size, controls[o.control].local_size);
        if (d < limit)
          return absl::InvalidArgumentError(absl::StrFormat(
              "%s.location %s is %g from the face point of sizing.local_controls[%d], closer than half the smaller "
              "local_size (%g): merge the two controls or move one",
              path, where(c.location), d, o.control, limit));
      }
    out.push_back(*source);
  }
  return out;
}

namespace {

// The nearest point of the surface (within the face `only`, or anywhere).
struct SurfacePoint {
  int face = -1;
  Vec3 point = Vec3::Zero();
  double distance = kUnreached;
};

SurfacePoint nearest_on_faces(const Surface& s, const Topology& topo, const Vec3& p) {
  SurfacePoint out;
  for (std::size_t f = 0; f < topo.faces.size(); ++f)
    for (int t : topo.faces[f].triangles) {
      const auto& tri = s.triangles[t];
      const Vec3 q = closest_point_on_triangle(p, s.nodes[tri[0]], s.nodes[tri[1]], s.nodes[tri[2]]).point;
      const double d = (q - p).norm();
      if (d < out.distance) out = {static_cast<int>(f), q, d};
    }
  return out;
}

struct EdgePoint {
  int edge = -1;
  Polyline3::Projection at;
};

// The nearest point of the edges of face `face` (every edge when face < 0).
EdgePoint nearest_on_edges(const Topology& topo, const std::vector<Polyline3>& lines, const Vec3& p, int face) {
  EdgePoint out;
  out.at.distance = kUnreached;
  auto visit = [&](int e) {
    const Polyline3::Projection q = lines[e].nearest(p);
    if (q.distance < out.at.distance) out = {e, q};
  };
  if (face < 0) {
    for (std::size_t e = 0; e < lines.size(); ++e) visit(static_cast<int>(e));
  } else {
    for (const FaceLoop& loop : topo.faces[face].loops)
      for (const EdgeUse& use : loop.uses) visit(use.edge);
  }
  return out;
}

// The CAD vertex nearest to p, and its distance.
std::pair<int, double> nearest_vertex(const Surface& s, const Topology& topo, const Vec3& p) {
  int best = -1;
  double best_d = kUnreached;
  for (std::size_t v = 0; v < topo.vertices.size(); ++v) {
    const double d = (s.nodes[topo.vertices[v].node] - p).norm();
    if (d < best_d) best_d = d, best = static_cast<int>(v);
  }
  return {best, best_d};
}

const char* kind_name(SourceKind k) {
  switch (k) {
    case SourceKind::kFaceVertex: return "a vertex control";
    case SourceKind::kEdgePoint: return "an edge point";
    case SourceKind::kFacePoint: return "a face point";
  }
  return "";
}

}  // namespace

std::vector<RequestWarning> snap_controls(const Surface& surface, const Topology& topology,
                                          const std::vector<Polyline3>& edge_lines,
                                          std::vector<LocalControl>& controls) {
  std::vector<RequestWarning> warnings;
  for (std::size_t i = 0; i < controls.size(); ++i) {
    LocalControl& c = controls[i];
    if (c.topology_ref != 0) continue;
    const double tol = c.local_size;
    const LocalControl before = c;
    std::string why;
    switch (c.kind) {
      case SourceKind::kFacePoint: {
        const SurfacePoint on = nearest_on_faces(surface, topology, c.location);
        if (on.face < 0 || on.distance > tol) break;
        const EdgePoint edge = nearest_on_edges(topology, edge_lines, on.point, on.face);
        if (edge.edge < 0 || edge.at.distance >= 0.5 * c.local_size) break;
        const auto [v, dv] = nearest_vertex(surface, topology, edge.at.point);
        why = absl::StrFormat("%g from the boundary of face %d, closer than half its local_size", edge.at.distance,
                              topology.faces[on.face].id);
        if (v >= 0 && dv < 0.5 * c.local_size) {
          c.kind = SourceKind::kFaceVertex;
          c.location = surface.nodes[topology.vertices[v].node];
        } else {
          c.kind = SourceKind::kEdgePoint;
          c.location = edge.at.point;
        }
        break;
      }
      case SourceKind::kEdgePoint: {
        const EdgePoint edge = nearest_on_edges(topology, edge_lines, c.location, -1);
        if (edge.edge < 0) break;
        const double length = edge_lines[edge.edge].length();
        const double to_end = std::min(edge.at.s, length - edge.at.s);
        if (edge.at.distance <= tol && to_end < 0.5 * c.local_size) {
          // Closer to an end than half its size, as a face point is to an
          // edge: the corner and the source would share one element.
          const auto [v, dv] = nearest_vertex(surface, topology, edge.at.point);
          if (v < 0 || dv >= 0.5 * c.local_size) break;
          why = to_end < 1e-3 * c.local_size
                    ? std::string("on a CAD vertex, not inside an edge")
                    : absl::StrFormat("%g from a CAD vertex along its edge, closer than half its local_size", to_end);
          c.kind = SourceKind::kFaceVertex;
          c.location = surface.nodes[topology.vertices[v].node];
        } else if (edge.at.distance > tol) {
          const SurfacePoint on = nearest_on_faces(surface, topology, c.location);
          if (on.face < 0 || on.distance > tol) break;
          why = absl::StrFormat("%g from the nearest CAD edge, more than its local_size, but on face %d",
                                edge.at.distance, topology.faces[on.face].id);
          c.kind = SourceKind::kFacePoint;
          c.location = on.point;
        }
        break;
      }
      case SourceKind::kFaceVertex: {
        const auto [v, dv] = nearest_vertex(surface, topology, c.location);
        if (v >= 0 && dv <= tol) break;
        const EdgePoint edge = nearest_on_edges(topology, edge_lines, c.location, -1);
        if (edge.edge >= 0 && edge.at.distance <= tol) {
          why = absl::StrFormat("%g from the nearest CAD vertex, more than its local_size, but on an edge",
                                v >= 0 ? dv : kUnreached);
          c.kind = SourceKind::kEdgePoint;
          c.location = edge.at.point;
          break;
        }
        const SurfacePoint on = nearest_on_faces(surface, topology, c.location);
        if (on.face < 0 || on.distance > tol) break;
        why = absl::StrFormat("%g from the nearest CAD vertex and edge, more than its local_size, but on face %d",
                              v >= 0 ? dv : kUnreached, topology.faces[on.face].id);
        c.kind = SourceKind::kFacePoint;
        c.location = on.point;
        break;
      }
    }
    if (why.empty()) continue;
    const std::string field = absl::StrFormat("sizing.local_controls[%d]", i);
    warnings.push_back({field, absl::StrFormat("%s at %s is %s: meshed as %s at %s", kind_name(before.kind),
                                               where(before.location), why, kind_name(c.kind), where(c.location))});
  }
  return warnings;
}

}  // namespace bicameral
