// File: input_features.cpp
// See input_features.h.
#include "tests/bench/measure/input_features.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

namespace bicameral::bench {
namespace {

constexpr double kPi = 3.14159265358979323846;

double angle_deg(const Vec3& u, const Vec3& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi;
}

// Union-find over integers (fans of triangle corners).
struct Sets {
  std::vector<int> parent;
  explicit Sets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void join(int a, int b) { parent[find(a)] = find(b); }
};

void classify_edges(const Surface& s, double feature_angle_deg, InputFeatures& f) {
  std::vector<std::tuple<int, int, int, int>> uses;  // (a, b, triangle, corner), a < b
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      uses.emplace_back(std::min(a, b), std::max(a, b), t, k);
    }
  std::sort(uses.begin(), uses.end());
  f.triangle_edges.assign(s.triangles.size(), {-1, -1, -1});
  for (std::size_t i = 0, j = 0; i < uses.size(); i = j) {
    InputEdge e;
    e.a = std::get<0>(uses[i]), e.b = std::get<1>(uses[i]);
    for (j = i; j < uses.size() && std::get<0>(uses[j]) == e.a && std::get<1>(uses[j]) == e.b; ++j) {
      e.triangles.push_back(std::get<2>(uses[j]));
      f.triangle_edges[std::get<2>(uses[j])][std::get<3>(uses[j])] = static_cast<int>(f.edges.size());
    }
    if (e.triangles.size() == 1) {
      e.kind = EdgeKind::kOpen;
    } else if (e.triangles.size() > 2) {
      e.kind = EdgeKind::kNonManifold;
    } else {
      const int t0 = e.triangles[0], t1 = e.triangles[1];
      // Both triangles run the edge the same way when they are oriented
      // against each other: then one normal is turned round.
      auto runs_forward = [&](int t) {
        for (int k = 0; k < 3; ++k)
          if (s.triangles[t][k] == e.a && s.triangles[t][(k + 1) % 3] == e.b) return true;
        return false;
      };
      const Vec3 n1 = runs_forward(t0) == runs_forward(t1) ? Vec3(-f.triangle_normals[t1]) : f.triangle_normals[t1];
      e.dihedral_deg = angle_deg(f.triangle_normals[t0], n1);
      const bool same_face = s.face_ids.empty() || s.face_ids[t0] == s.face_ids[t1];
      e.kind = !same_face                             ? EdgeKind::kFaceBoundary
               : e.dihedral_deg > feature_angle_deg ? EdgeKind::kCrease
                                                    : EdgeKind::kInterior;
    }
    f.edges.push_back(std::move(e));
  }
}

// Corners and radii of the feature curves.
void find_corners(const Surface& s, double feature_angle_deg, InputFeatures& f) {
  const std::size_t n = s.nodes.size();
  f.corner.assign(n, 0);
  f.node_radius.assign(n, INFINITY);
  for (std::size_t v = 0; v < n; ++v) {
    const auto& fe = f.node_features[v];
    if (fe.empty()) continue;
    if (fe.size() != 2) {
      f.corner[v] = 1;
      continue;
    }
    auto other = [&](int e) { return f.edges[e].a == static_cast<int>(v) ? f.edges[e].b : f.edges[e].a; };
    const Vec3& a = s.nodes[other(fe[0])];
    const Vec3& p = s.nodes[v];
    const Vec3& b = s.nodes[other(fe[1])];
    if (angle_deg(p - a, b - p) > feature_angle_deg) {
      f.corner[v] = 1;
      continue;
    }
    const double twice_area = (p - a).cross(b - a).norm();
    const double product = (p - a).norm() * (b - p).norm() * (b - a).norm();
    // Collinear to rounding: a straight curve.
    if (twice_area > 1e-12 * product / std::max((b - a).norm(), 1e-300)) f.node_radius[v] = product / (2 * twice_area);
  }
}

// At each corner, the angle of each fan of its triangles between feature edges.
void find_corner_angles(const Surface& s, InputFeatures& f) {
  const int corners = static_cast<int>(3 * s.triangles.size());
  Sets fans(corners);
  for (const InputEdge& e : f.edges) {
    if (e.feature() || e.triangles.size() != 2) continue;
    auto corner_of = [&](int t, int node) {
      for (int k = 0; k < 3; ++k)
        if (s.triangles[t][k] == node) return 3 * t + k;
      return -1;
    };
    for (int node : {e.a, e.b}) fans.join(corner_of(e.triangles[0], node), corner_of(e.triangles[1], node));
  }
  std::vector<double> sum(corners, 0.0);
  for (int t = 0; t < static_cast<int>(s.triangles.size()); ++t)
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = s.nodes[s.triangles[t][k]];
      const double a = angle_deg(s.nodes[s.triangles[t][(k + 1) % 3]] - p, s.nodes[s.triangles[t][(k + 2) % 3]] - p);
      sum[fans.find(3 * t + k)] += a;
    }
  std::vector<int> sharp;
  for (int c = 0; c < corners; ++c)
    if (fans.find(c) == c && f.corner[s.triangles[c / 3][c % 3]]) {
      f.smallest_corner_deg = std::min(f.smallest_corner_deg, sum[c]);
      if (sum[c] < kSharpCornerDeg) sharp.push_back(s.triangles[c / 3][c % 3]);
    }
  std::sort(sharp.begin(), sharp.end());
  sharp.erase(std::unique(sharp.begin(), sharp.end()), sharp.end());
  for (int node : sharp) f.sharp_corners.push_back(s.nodes[node]);
}

}  // namespace

std::size_t InputFeatures::count(EdgeKind kind) const {
  return std::count_if(edges.begin(), edges.end(), [&](const InputEdge& e) { return e.kind == kind; });
}

double InputFeatures::edge_radius(int e) const {
  double r = INFINITY;
  for (int v : {edges[e].a, edges[e].b})
    if (!corner[v]) r = std::min(r, node_radius[v]);
  return r;
}

std::vector<int> InputFeatures::feature_edges() const {
  std::vector<int> out;
  for (int e = 0; e < static_cast<int>(edges.size()); ++e)
    if (edges[e].feature()) out.push_back(e);
  return out;
}

InputFeatures find_input_features(const Surface& s, double feature_angle_deg) {
  InputFeatures f;
  Eigen::AlignedBox3d box;
  for (const Vec3& p : s.nodes) box.extend(p);
  f.diagonal = s.nodes.empty() ? 0 : box.diagonal().norm();
  for (const auto& t : s.triangles) {
    const Vec3 n = (s.nodes[t[1]] - s.nodes[t[0]]).cross(s.nodes[t[2]] - s.nodes[t[0]]);
    f.triangle_normals.push_back(n.norm() > 0 ? Vec3(n.normalized()) : Vec3::Zero());
  }
  classify_edges(s, feature_angle_deg, f);
  f.node_edges.assign(s.nodes.size(), {});
  f.node_features.assign(s.nodes.size(), {});
  for (int e = 0; e < static_cast<int>(f.edges.size()); ++e)
    for (int v : {f.edges[e].a, f.edges[e].b}) {
      f.node_edges[v].push_back(e);
      if (f.edges[e].feature()) f.node_features[v].push_back(e);
    }
  find_corners(s, feature_angle_deg, f);
  find_corner_angles(s, f);
  return f;
}

}  // namespace bicameral::bench
