// File: validate_surface.cpp
// See validate_surface.h. Every pairwise check (duplicates, shared edges,
// coincident nodes) sorts keys and compares neighbours, so no check is
// quadratic.
#include "core/validate/validate_surface.h"

#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <cmath>
#include <numeric>
#include <tuple>
#include <vector>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/geom/predicates.h"
#include "core/mesh/planar_tolerance.h"
#include "core/mesh/sort_polling.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

namespace {

std::string tri(std::size_t t) { return absl::StrCat("surface.triangles[", t, "]"); }

absl::Status check_sizes(const Surface& s, const SurfaceLimits& limits) {
  if (s.triangles.size() > limits.max_triangles) {
    return absl::ResourceExhaustedError(absl::StrCat("surface.triangles has ", s.triangles.size(),
                                                     " entries, over the limit max_triangles = ", limits.max_triangles));
  }
  if (s.nodes.size() > limits.max_nodes) {
    return absl::ResourceExhaustedError(
        absl::StrCat("surface.nodes has ", s.nodes.size(), " entries, over the limit max_nodes = ", limits.max_nodes));
  }
  if (s.triangles.empty()) return absl::InvalidArgumentError("surface.triangles is empty");
  if (!s.face_ids.empty() && s.face_ids.size() != s.triangles.size()) {
    return absl::InvalidArgumentError(absl::StrCat("surface.face_ids has ", s.face_ids.size(),
                                                   " entries but surface.triangles has ", s.triangles.size()));
  }
  return absl::OkStatus();
}

absl::Status check_nodes_and_hints(const Surface& s) {
  static constexpr const char* kAxis[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      const double v = s.nodes[i][k];
      if (std::isfinite(v)) continue;
      const char* what = std::isnan(v) ? "NaN" : (v > 0 ? "inf" : "-inf");
      return absl::InvalidArgumentError(absl::StrCat("surface.nodes[", i, "].", kAxis[k], " is ", what));
    }
  }
  const std::size_t n = s.nodes.size();
  for (std::size_t i = 0; i < s.corner_hints.size(); ++i) {
    const int c = s.corner_hints[i];
    if (c < 0 || static_cast<std::size_t>(c) >= n) {
      return absl::InvalidArgumentError(
          absl::StrCat("surface.corner_hints[", i, "] = ", c, " is out of range [0, ", n, ")"));
    }
  }
  return absl::OkStatus();
}

bool exactly_collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Collinear in 3D exactly when collinear in all three coordinate planes.
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3;
    const Vec2 a2(a[k], a[i]), b2(b[k], b[i]), c2(c[k], c[i]);
    if (orient2d(a2, b2, c2) != Orientation::kZero) return false;
  }
  return true;
}

absl::Status check_shape(const Surface& s, std::size_t t) {
  const Vec3& a = s.nodes[s.triangles[t][0]];
  const Vec3& b = s.nodes[s.triangles[t][1]];
  const Vec3& c = s.nodes[s.triangles[t][2]];
  if (exactly_collinear(a, b, c)) {
    return absl::InvalidArgumentError(absl::StrCat(tri(t), " is degenerate: its nodes are collinear (area 0)"));
  }
  const double area = 0.5 * (b - a).cross(c - a).norm();
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  if (!(area > 1e-12 * longest2)) {
    return absl::InvalidArgumentError(absl::StrFormat("%s is degenerate: area %g for a longest edge of %g",
                                                      tri(t), area, std::sqrt(longest2)));
  }
  return absl::OkStatus();
}

// Every 65536th item: the token's status (cancel may be null).
absl::Status poll(const CancelToken* cancel, std::size_t i) {
  return cancel != nullptr && (i & 65535) == 65535 ? cancel->check() : absl::OkStatus();
}

absl::Status check_triangles(const Surface& s, const CancelToken* cancel) {
  const std::size_t n = s.nodes.size();
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const auto& v = s.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (v[k] < 0 || static_cast<std::size_t>(v[k]) >= n) {
        return absl::InvalidArgumentError(
            absl::StrCat(tri(t), "[", k, "] = ", v[k], " is out of range [0, ", n, ")"));
      }
    }
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      const int r = v[0] == v[1] || v[0] == v[2] ? v[0] : v[1];
      return absl::InvalidArgumentError(absl::StrCat(tri(t), " = (", v[0], ", ", v[1], ", ", v[2],
                                                     ") repeats node ", r));
    }
    if (!s.face_ids.empty() && s.face_ids[t] < 1) {
      return absl::InvalidArgumentError(absl::StrCat("surface.face_ids[", t, "] = ", s.face_ids[t], " is below 1"));
    }
  }
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    BICAMERAL_RETURN_IF_ERROR(poll(cancel, t));
    BICAMERAL_RETURN_IF_ERROR(check_shape(s, t));
  }
  return absl::OkStatus();
}

absl::Status check_duplicates(const Surface& s, const CancelToken* cancel) {
  std::vector<std::pair<std::array<int, 3>, int>> keys(s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    BICAMERAL_RETURN_IF_ERROR(poll(cancel, t));
    std::array<int, 3> v = s.triangles[t];
    std::sort(v.begin(), v.end());
    keys[t] = {v, static_cast<int>(t)};
  }
  BICAMERAL_RETURN_IF_ERROR(sort_polling(keys.begin(), keys.end(), std::less<>(), cancel));
  for (std::size_t k = 1; k < keys.size(); ++k) {
    if (keys[k].first == keys[k - 1].first) {
      return absl::InvalidArgumentError(absl::StrCat(tri(keys[k].second), " has the same nodes as ",
                                                     tri(keys[k - 1].second)));
    }
  }
  return absl::OkStatus();
}

struct EdgeUse {
  int face;
  int lo, hi;  // node indices, lo < hi
  int triangle;
  bool forward;  // the triangle goes lo -> hi
  bool operator<(const EdgeUse& o) const {
    return std::tie(face, lo, hi, triangle) < std::tie(o.face, o.lo, o.hi, o.triangle);
  }
};

constexpr double kPi = 3.14159265358979323846;
// Two triangles of a face whose normals are this close to opposite (1 degree)
// fold back onto each other.
const double kCosFoldedFlat = -std::cos(kPi / 180.0);

Vec3 triangle_cross(const Surface& s, int t) {
  const auto& v = s.triangles[t];
  return (s.nodes[v[1]] - s.nodes[v[0]]).cross(s.nodes[v[2]] - s.nodes[v[0]]);
}

absl::Status check_edge_group(const Surface& s, const std::vector<EdgeUse>& e, std::size_t begin, std::size_t end) {
  const EdgeUse& first = e[begin];
  const std::string face = s.face_ids.empty() ? "the surface" : absl::StrCat("face ", first.face);
  if (end - begin > 2 && !s.face_ids.empty()) {
    return absl::InvalidArgumentError(absl::StrCat(tri(first.triangle), ", ", tri(e[begin + 1].triangle), " and ",
                                                   tri(e[begin + 2].triangle), " share edge (", first.lo, ", ",
                                                   first.hi, ") in ", face, ": non-manifold within a face"));
  }
  if (end - begin == 2 && first.forward == e[begin + 1].forward) {
    const int from = first.forward ? first.lo : first.hi;
    const int to = first.forward ? first.hi : first.lo;
    return absl::InvalidArgumentError(absl::StrCat(tri(first.triangle), " and ", tri(e[begin + 1].triangle),
                                                   " both use edge ", from, "->", to, " in ", face,
                                                   ": inconsistent orientation"));
  }
  if (end - begin == 2) {
    // Folded flat, the two triangles cover the same ground with opposite
    // normals: no surface does that, and which of them lies under a point
    // of the mesh becomes a tie.
    const Vec3 n0 = triangle_cross(s, first.triangle), n1 = triangle_cross(s, e[begin + 1].triangle);
    const double cos_angle = n0.dot(n1) / (n0.norm() * n1.norm());
    if (cos_angle < kCosFoldedFlat)
      return absl::InvalidArgumentError(absl::StrFormat(
          "%s and %s fold back onto each other across edge (%d, %d) in %s (their normals are %.4g degrees apart): "
          "the surface overlaps itself there (a node out of place or a flipped triangle?)",
          tri(first.triangle), tri(e[begin + 1].triangle), first.lo, first.hi, face,
          std::acos(std::clamp(cos_angle, -1.0, 1.0)) * 180.0 / kPi));
  }
  return absl::OkStatus();
}

absl::Status check_edges(const Surface& s, const CancelToken* cancel) {
  std::vector<EdgeUse> edges;
  edges.reserve(3 * s.triangles.size());
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const int face = s.face_ids.empty() ? 0 : s.face_ids[t];
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      edges.push_back({face, std::min(a, b), std::max(a, b), static_cast<int>(t), a < b});
    }
  }
  BICAMERAL_RETURN_IF_ERROR(sort_polling(edges.begin(), edges.end(), std::less<>(), cancel));
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= edges.size(); ++k) {
    const bool same = k < edges.size() && edges[k].face == edges[begin].face && edges[k].lo == edges[begin].lo &&
                      edges[k].hi == edges[begin].hi;
    if (same) continue;
    BICAMERAL_RETURN_IF_ERROR(check_edge_group(s, edges, begin, k));
    begin = k;
  }
  return absl::OkStatus();
}

absl::Status check_coincident_nodes(const Surface& s, const CancelToken* cancel) {
  std::vector<int> used;
  std::vector<bool> is_used(s.nodes.size(), false);
  for (const auto& t : s.triangles) {
    for (int v : t) is_used[v] = true;
  }
  for (std::size_t i = 0; i < s.nodes.size(); ++i) {
    if (is_used[i]) used.push_back(static_cast<int>(i));
  }
  const auto key = [&](int i) { return std::make_tuple(s.nodes[i].x(), s.nodes[i].y(), s.nodes[i].z(), i); };
  BICAMERAL_RETURN_IF_ERROR(
      sort_polling(used.begin(), used.end(), [&](int a, int b) { return key(a) < key(b); }, cancel));
  for (std::size_t k = 1; k < used.size(); ++k) {
    const Vec3& p = s.nodes[used[k]];
    if (p == s.nodes[used[k - 1]]) {
      return absl::InvalidArgumentError(absl::StrFormat("surface.nodes[%d] and surface.nodes[%d] are coincident at (%.17g, %.17g, %.17g)",
                                                        used[k - 1], used[k], p.x(), p.y(), p.z()));
    }
  }
  return absl::OkStatus();
}

// A face that lies in one plane (every node within kPlanarRelativeTolerance
// of its extent from the plane of its area-weighted normal, as the charts judge)
// has every triangle facing one way; one facing the other way folds over
// the face (the fuzzer's triangle spanning the plate, turned over, sharing
// no edge with it): the same tie of reference normals as a fold.
absl::Status check_planar_faces_face_one_way(const Surface& s, const CancelToken* cancel) {
  struct Face {
    Vec3 normal = Vec3::Zero(), weighted = Vec3::Zero(), lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    double area = 0;
    std::vector<int> triangles;
  };
  std::map<int, Face> faces;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    BICAMERAL_RETURN_IF_ERROR(poll(cancel, t));
    Face& f = faces[s.face_ids.empty() ? 0 : s.face_ids[t]];
    const Vec3 n = triangle_cross(s, static_cast<int>(t));
    const auto& v = s.triangles[t];
    f.normal += n;
    f.weighted += n.norm() * (s.nodes[v[0]] + s.nodes[v[1]] + s.nodes[v[2]]) / 3.0;
    f.area += n.norm();
    for (int k = 0; k < 3; ++k) f.lo = f.lo.cwiseMin(s.nodes[v[k]]), f.hi = f.hi.cwiseMax(s.nodes[v[k]]);
    f.triangles.push_back(static_cast<int>(t));
  }
  for (const auto& [id, f] : faces) {
    const double extent = (f.hi - f.lo).norm();
    const double length = f.normal.norm();
    if (!(extent > 0) || !(f.area > 0)) continue;
    const Vec3 centre = f.weighted / f.area;
    bool planar = length > 1e-12 * f.area;
    for (std::size_t i = 0; planar && i < f.triangles.size(); ++i)
      for (int node : s.triangles[f.triangles[i]])
        planar = planar && std::abs((s.nodes[node] - centre).dot(f.normal)) <= kPlanarRelativeTolerance * extent * length;
    if (!planar) continue;
    for (int t : f.triangles)
      if (triangle_cross(s, t).dot(f.normal) <= 0)
        return absl::InvalidArgumentError(absl::StrFormat(
            "%s faces against the rest of %s, which lies in one plane: the face folds over itself there (a "
            "flipped triangle?)",
            tri(t), s.face_ids.empty() ? std::string("the surface") : absl::StrCat("face ", id)));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status validate_surface(const Surface& s, const SurfaceLimits& limits, const CancelToken* cancel) {
  BICAMERAL_RETURN_IF_ERROR(check_sizes(s, limits));
  BICAMERAL_RETURN_IF_ERROR(check_nodes_and_hints(s));
  BICAMERAL_RETURN_IF_ERROR(check_triangles(s, cancel));
  BICAMERAL_RETURN_IF_ERROR(check_duplicates(s, cancel));
  BICAMERAL_RETURN_IF_ERROR(check_edges(s, cancel));
  BICAMERAL_RETURN_IF_ERROR(check_coincident_nodes(s, cancel));
  return check_planar_faces_face_one_way(s, cancel);
}

}  // namespace bicameral
