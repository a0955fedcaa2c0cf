// Shared helpers of the chamber tests: polygon plates as Surfaces, the real
// pipeline (prepare_surface + mesh_face) on them, and the chamber statistics
// the targets are stated in.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "core/io/read_surface.h"
#include "core/pipeline/mesh_face.h"
#include "core/pipeline/prepare_surface.h"

namespace bicameral::testing {

// A planar polygon plate (counter-clockwise in z = 0), ear-clipped; every
// polygon corner is a CAD vertex.
inline Surface polygon_plate(const std::vector<Vec2>& poly) {
  Surface s;
  for (const Vec2& p : poly) s.nodes.push_back(Vec3(p.x(), p.y(), 0));
  std::vector<int> left(poly.size());
  for (std::size_t i = 0; i < poly.size(); ++i) left[i] = static_cast<int>(i);
  auto cross = [&](int a, int b, int c) {
    return (poly[b] - poly[a]).x() * (poly[c] - poly[a]).y() - (poly[b] - poly[a]).y() * (poly[c] - poly[a]).x();
  };
  for (int guard = 0; left.size() > 3 && guard < 10000; ++guard) {
    const std::size_t n = left.size();
    for (std::size_t i = 0; i < n; ++i) {
      const int a = left[(i + n - 1) % n], b = left[i], c = left[(i + 1) % n];
      if (cross(a, b, c) <= 0) continue;
      bool ear = true;
      for (int p : left)
        if (p != a && p != b && p != c && cross(a, b, p) >= 0 && cross(b, c, p) >= 0 && cross(c, a, p) >= 0) ear = false;
      if (!ear) continue;
      s.triangles.push_back({a, b, c});
      left.erase(left.begin() + i);
      break;
    }
  }
  s.triangles.push_back({left[0], left[1], left[2]});
  s.face_ids.assign(s.triangles.size(), 1);
  for (std::size_t i = 0; i < poly.size(); ++i) s.corner_hints.push_back(static_cast<int>(i));
  return s;
}

inline Surface sample(const std::string& name) {
  auto s = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/" + name);
  EXPECT_TRUE(s.ok()) << s.status();
  return s.ok() ? *s : Surface{};
}

inline LocalControl control(SourceKind kind, Vec3 at, double size, double radius) {
  LocalControl c;
  c.kind = kind;
  c.location = at;
  c.local_size = size;
  c.radius = radius;
  return c;
}

struct Meshed {
  std::shared_ptr<const PreparedSurface> prepared;
  std::vector<FaceResult> faces;
};

inline Meshed run(const Surface& surface, double global_size, std::vector<LocalControl> controls,
                  ElementType element = ElementType::kTriangle) {
  SizingRequest sizing;
  sizing.global_size = global_size;
  sizing.element_type = element;
  sizing.local_controls = std::move(controls);
  Meshed out;
  auto prepared = prepare_surface(surface, sizing, {}, PipelineLimits{});
  EXPECT_TRUE(prepared.ok()) << prepared.status();
  if (!prepared.ok()) return out;
  out.prepared = *prepared;
  for (std::size_t f = 0; f < out.prepared->topology.faces.size(); ++f) {
    auto r = mesh_face(*out.prepared, static_cast<int>(f));
    EXPECT_TRUE(r.ok()) << r.status();
    if (r.ok()) out.faces.push_back(*std::move(r));
  }
  return out;
}

inline double angle_deg(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 u = b - a, v = c - a;
  return std::acos(std::clamp(u.dot(v) / (u.norm() * v.norm()), -1.0, 1.0)) * 180 / M_PI;
}

inline double min_angle(const FaceMesh& m, std::size_t e) {
  const Vec3 &a = m.nodes[m.elements[3 * e]], &b = m.nodes[m.elements[3 * e + 1]], &c = m.nodes[m.elements[3 * e + 2]];
  return std::min({angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
}

// The numbers of the targets, over the chamber elements of a face
// (or only those whose centroid `select` accepts, when given).
struct ChamberStats {
  std::size_t elements = 0;
  double min_angle = 180;
  double share_50 = 0;         // elements with min angle >= 50°
  double share_length = 0;     // edges with length / target in [0.8, 1.25]
  std::size_t edges = 0;
  double outer_min = INFINITY, outer_max = 0;  // distance of free chamber nodes from the source
  double reach = 0;            // farthest chamber node from the source
};

inline ChamberStats chamber_stats(const FaceMesh& m, const Vec3& source,
                                  const std::function<double(const Vec3&)>& target,
                                  const std::function<bool(const Vec3&)>& select = nullptr) {
  ChamberStats s;
  std::size_t good = 0;
  std::map<std::pair<int, int>, int> edge_count;
  std::set<std::pair<int, int>> boundary;  // edges of the face boundary (non-chamber side)
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    if (m.zones[e] != Zone::kChamber) continue;
    const Vec3 centroid = (m.nodes[m.elements[3 * e]] + m.nodes[m.elements[3 * e + 1]] + m.nodes[m.elements[3 * e + 2]]) / 3;
    if (select && !select(centroid)) continue;
    ++s.elements;
    const double a = min_angle(m, e);
    s.min_angle = std::min(s.min_angle, a);
    good += a >= 50.0;
    for (int k = 0; k < 3; ++k) {
      int u = m.elements[3 * e + k], v = m.elements[3 * e + (k + 1) % 3];
      ++edge_count[{std::min(u, v), std::max(u, v)}];
      s.reach = std::max(s.reach, (m.nodes[u] - source).norm());
    }
  }
  // Edges of every element: a chamber edge with a residual neighbour is free.
  std::map<std::pair<int, int>, int> all;
  for (std::size_t e = 0; e < m.element_count(); ++e)
    for (int k = 0; k < 3; ++k) {
      int u = m.elements[3 * e + k], v = m.elements[3 * e + (k + 1) % 3];
      ++all[{std::min(u, v), std::max(u, v)}];
    }
  std::size_t ok_len = 0;
  for (const auto& [edge, n] : edge_count) {
    const Vec3 &p = m.nodes[edge.first], &q = m.nodes[edge.second];
    const double ratio = (p - q).norm() / target(0.5 * (p + q));
    ok_len += ratio >= 0.8 && ratio <= 1.25;
    if (n == 1 && all[edge] == 2)  // free edge: the residual is on its other side
      for (int v : {edge.first, edge.second}) {
        const double d = (m.nodes[v] - source).norm();
        s.outer_min = std::min(s.outer_min, d), s.outer_max = std::max(s.outer_max, d);
      }
  }
  s.edges = edge_count.size();
  s.share_50 = s.elements ? static_cast<double>(good) / s.elements : 0;
  s.share_length = s.edges ? static_cast<double>(ok_len) / s.edges : 0;
  return s;
}

inline std::string describe(const ChamberStats& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "elements %zu, min angle %.2f, share>=50 %.4f, edges %zu, share len in [0.8,1.25] %.4f, free nodes at "
                "[%.3f, %.3f], reach %.3f",
                s.elements, s.min_angle, s.share_50, s.edges, s.share_length, s.outer_min, s.outer_max, s.reach);
  return buf;
}

// Pseudo-random chamber trials (chamber_robustness_test, quad_chambers_test).
// BICAMERAL_CHAMBER_TRIALS sets how many; BICAMERAL_CHAMBER_TRIAL=K runs
// only trial K (the others are still drawn, so K is the same case) and
// prints its controls. Odd trials use the holed plate (120 x 80, hole of
// radius 15 at (60, 40)), even ones the plate (100 x 100).
struct TrialPart {
  bool on_hole = false;
  double width = 100, height = 100;
};
inline TrialPart trial_part(int trial) {
  TrialPart p;
  p.on_hole = trial % 2 == 1;
  if (p.on_hole) p.width = 120, p.height = 80;
  return p;
}
inline int trial_count(int fallback) {
  const char* n = std::getenv("BICAMERAL_CHAMBER_TRIALS");
  return n ? std::atoi(n) : fallback;
}
inline bool one_trial() { return std::getenv("BICAMERAL_CHAMBER_TRIAL") != nullptr; }
inline bool skip_trial(int trial) { return one_trial() && trial != std::atoi(std::getenv("BICAMERAL_CHAMBER_TRIAL")); }
// A point drawn over the part (two draws of u), moved out of the hole and at
// least `margin` inside the boundary.
template <class Draw>
Vec3 random_face_point(Draw&& u, const TrialPart& part, double margin) {
  const double x = u(), y = u();
  Vec3 at(x * part.width, y * part.height, 0);
  if (part.on_hole && (at - Vec3(60, 40, 0)).norm() < 16) at = Vec3(60 + 17, 40, 0);
  return Vec3(std::clamp(at.x(), margin, part.width - margin), std::clamp(at.y(), margin, part.height - margin), 0);
}

// The area enclosed by a face's discretized boundary loops (holes
// subtracted), and its boundary segments by (smaller, larger) node id.
inline double boundary_polygon(const PreparedSurface& p, int face_id,
                               std::set<std::pair<std::int64_t, std::int64_t>>* segments = nullptr) {
  double polygon = 0;
  for (const auto& face : p.topology.faces) {
    if (face.id != face_id) continue;
    Vec3 normal = Vec3::Zero();
    for (int t : face.triangles) {
      const auto& tri = p.surface.triangles[t];
      normal += (p.surface.nodes[tri[1]] - p.surface.nodes[tri[0]]).cross(p.surface.nodes[tri[2]] - p.surface.nodes[tri[0]]);
    }
    normal.normalize();
    Vec3 twice = Vec3::Zero();
    for (const auto& loop : face.loops)
      for (const auto& use : loop.uses) {
        const auto& d = p.boundary.edges[use.edge];
        const std::size_t n = d.curve_points.size();  // where the mesh's boundary nodes lie
        for (std::size_t i = 0; i + 1 < n; ++i) {
          const std::size_t a = use.forward ? i : n - 1 - i, b = use.forward ? i + 1 : n - 2 - i;
          twice += d.curve_points[a].cross(d.curve_points[b]);
          if (segments) segments->insert({std::min(d.node_ids[a], d.node_ids[b]), std::max(d.node_ids[a], d.node_ids[b])});
        }
      }
    polygon = 0.5 * twice.dot(normal);
  }
  return polygon;
}

// The face mesh is valid: every element counter-clockwise about +z... (the
// face normal), area equal to the boundary polygon's, conforming edges (each
// interior edge in two elements, each boundary segment in one).
inline void expect_valid_face(const PreparedSurface& p, const FaceResult& f) {
  const FaceMesh& m = f.mesh;
  EXPECT_EQ(f.quality.inverted, 0u);
  EXPECT_EQ(f.quality.degenerate, 0u);
  double area = 0;
  std::map<std::pair<std::int64_t, std::int64_t>, int> uses;
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    const Vec3 &a = m.nodes[m.elements[3 * e]], &b = m.nodes[m.elements[3 * e + 1]], &c = m.nodes[m.elements[3 * e + 2]];
    area += 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) {
      std::int64_t u = m.node_ids[m.elements[3 * e + k]], v = m.node_ids[m.elements[3 * e + (k + 1) % 3]];
      ++uses[{std::min(u, v), std::max(u, v)}];
    }
  }
  // Boundary polygon area and segments.
  std::set<std::pair<std::int64_t, std::int64_t>> segments;
  const double polygon = boundary_polygon(p, m.face_id, &segments);
  EXPECT_NEAR(area, polygon, 1e-9 * std::abs(polygon));
  int bad = 0;
  for (const auto& [edge, n] : uses) {
    const bool on_boundary = segments.count(edge) > 0;
    if (n != (on_boundary ? 1 : 2)) ++bad;
  }
  EXPECT_EQ(bad, 0) << "non-conforming edges";
  for (const auto& s : segments) EXPECT_EQ(uses.count(s), 1u) << "a boundary segment is not an element edge";
}

}  // namespace bicameral::testing

namespace bicameral::testing {

// Writes the part of a face mesh inside [lo, hi] (x, y) as an SVG (chamber
// elements blue, residual grey) when BICAMERAL_CHAMBER_SVG_DIR is set.
inline void maybe_write_svg(const FaceMesh& m, const std::string& name, Vec2 lo, Vec2 hi) {
  const char* dir = std::getenv("BICAMERAL_CHAMBER_SVG_DIR");
  if (dir == nullptr) return;
  FILE* f = std::fopen((std::string(dir) + "/" + name + ".svg").c_str(), "w");
  if (f == nullptr) return;
  const double scale = 800.0 / std::max(hi.x() - lo.x(), hi.y() - lo.y());
  std::fprintf(f, "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f'>\n",
               (hi.x() - lo.x()) * scale, (hi.y() - lo.y()) * scale);
  for (std::size_t e = 0; e < m.element_count(); ++e) {
    std::string pts;
    bool inside = false;
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = m.nodes[m.elements[3 * e + k]];
      inside = inside || (p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y());
      pts += std::to_string((p.x() - lo.x()) * scale) + "," + std::to_string((hi.y() - p.y()) * scale) + " ";
    }
    if (!inside) continue;
    const bool chamber = m.zones[e] == Zone::kChamber;
    const double a = min_angle(m, e);
    const char* fill = !chamber ? "#eeeeee" : a < 30 ? "#ff4040" : a < 50 ? "#ffb040" : "#a0c8ff";
    std::fprintf(f, "<polygon points='%s' fill='%s' stroke='black' stroke-width='0.5'/>\n", pts.c_str(), fill);
  }
  std::fprintf(f, "</svg>\n");
  std::fclose(f);
}

}  // namespace bicameral::testing
