// File: cut_closed_faces.cpp
// The principal plane (area-weighted covariance of the triangle centroids),
// signed node distances with the snap that avoids slivers, each crossing
// triangle of the region split into two or three, and the triangles beside
// a crossed edge split at its crossing.
#include "core/topology/cut_closed_faces.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

#include "absl/container/flat_hash_map.h"

namespace bicameral {
namespace {

// A crossing closer than this share of its edge to an end passes through the end.
constexpr double kSnapShare = 0.15;

struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
};

// A principal axis of a region and how well a cut across it flattens.
struct Axis {
  Vec3 direction = Vec3::UnitX();
  double score = 0;          // projected area, below
  double lo = 0, hi = 0;     // the region's extent along it, from the centroid
};

// The principal axes through the area centroid, each scored by the signed
// area of the region's triangles projected on its plane from each side: for
// a closed surface, twice the area of the solid's cross-section. The best
// plane leaves pieces that are graphs over it (a torus is cut along its
// equator into two flat rings, an ellipsoid across its shortest axis), which
// flatten with the least distortion. Best first; ties: the longer axis.
std::vector<Axis> principal_axes(const Surface& s, const std::vector<int>& region, Vec3& centroid) {
  double area = 0;
  Vec3 first = Vec3::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (int t : region) {
    const auto& tri = s.triangles[t];
    const Vec3 &a = s.nodes[tri[0]], &b = s.nodes[tri[1]], &c = s.nodes[tri[2]];
    const double w = 0.5 * (b - a).cross(c - a).norm();
    const Vec3 mid = (a + b + c) / 3.0;
    area += w;
    first += w * mid;
    second += w * mid * mid.transpose();
  }
  std::vector<Axis> axes;
  if (!(area > 0)) return axes;
  centroid = first / area;
  const Eigen::Matrix3d covariance = second / area - centroid * centroid.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  for (int k = 2; k >= 0; --k) {  // eigenvalues increase: the longest axis first
    Axis axis;
    axis.direction = solver.eigenvectors().col(k).normalized();
    for (int t : region) {
      const auto& tri = s.triangles[t];
      const Vec3 &a = s.nodes[tri[0]], &b = s.nodes[tri[1]], &c = s.nodes[tri[2]];
      const double side = ((a + b + c) / 3.0 - centroid).dot(axis.direction);
      axis.score += 0.5 * (b - a).cross(c - a).dot(axis.direction) * (side >= 0 ? 1.0 : -1.0);
      for (const Vec3* p : {&a, &b, &c}) {
        const double d = (*p - centroid).dot(axis.direction);
        axis.lo = std::min(axis.lo, d), axis.hi = std::max(axis.hi, d);
      }
    }
    axes.push_back(axis);
  }
  std::stable_sort(axes.begin(), axes.end(), [](const Axis& x, const Axis& y) { return x.score > y.score * (1 + 1e-6); });
  return axes;
}

// The plane: the best axis, or one scoring at least 80% of it, through the
// centroid or moved along the axis by up to 30% of the region's extent, so
// that it keeps clear of every control near the region (a chamber then lies
// in one piece); failing that, the plane with the most clearance.
Plane cut_plane(const Surface& s, const std::vector<int>& region, const std::vector<CutClearance>& clearance) {
  Plane plane;
  const std::vector<Axis> axes = principal_axes(s, region, plane.point);
  if (axes.empty()) return plane;
  plane.normal = axes.front().direction;
  Eigen::AlignedBox3d box;
  for (int t : region)
    for (int n : s.triangles[t]) box.extend(s.nodes[n]);
  std::vector<const CutClearance*> near;
  for (const CutClearance& c : clearance)
    if (box.exteriorDistance(c.point) <= c.radius) near.push_back(&c);
  if (near.empty()) return plane;
  constexpr int kSteps = 18;  // offsets of 30% / 18 of the extent
  double best = -std::numeric_limits<double>::infinity();
  Plane best_plane = plane;
  for (const Axis& axis : axes) {
    if (axis.score < 0.8 * axes.front().score) break;
    const double step = 0.3 * (axis.hi - axis.lo) / kSteps;
    for (int k = 0; k <= 2 * kSteps; ++k) {
      const double offset = (k % 2 ? 1 : -1) * step * ((k + 1) / 2);  // 0, +1, -1, +2, ...
      double margin = std::numeric_limits<double>::infinity();
      for (const CutClearance* c : near)
        margin = std::min(margin, std::abs((c->point - plane.point).dot(axis.direction) - offset) - c->radius);
      if (margin >= 0) return Plane{plane.point + offset * axis.direction, axis.direction};
      if (margin > best) best = margin, best_plane = Plane{plane.point + offset * axis.direction, axis.direction};
    }
  }
  return best_plane;
}

std::uint64_t pair_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

int sign_of(double d) { return d > 0 ? 1 : (d < 0 ? -1 : 0); }

// Writes a split triangle's parts: the first in the parent's place.
struct Emitter {
  Surface& s;
  PlaneCut& out;
  void operator()(std::size_t parent, bool first, const std::array<int, 3>& tri, int side) {
    if (first) {
      s.triangles[parent] = tri;
      out.side[parent] = side;
      return;
    }
    s.triangles.push_back(tri);
    if (!s.face_ids.empty()) s.face_ids.push_back(s.face_ids[parent]);
    out.side.push_back(side);
  }
};

// A region triangle by the signs of its nodes: kept, or split through the crossings.
template <typename Cross>
void split_region_triangle(std::size_t t, const std::array<int, 3>& tri, const int sg[3], const Surface& s,
                           Cross& cross, Emitter& emit) {
  int positive = 0, negative = 0;
  for (int k = 0; k < 3; ++k) positive += sg[k] > 0, negative += sg[k] < 0;
  if (positive == 0 || negative == 0) {
    emit.out.side[t] = negative > 0 ? -1 : 1;
    return;
  }
  if (positive + negative == 2) {
    // One node on the plane: two triangles through it.
    int z = 0;
    while (sg[z] != 0) ++z;
    const int a = tri[(z + 1) % 3], b = tri[(z + 2) % 3], p = cross(a, b);
    emit(t, true, {tri[z], a, p}, sg[(z + 1) % 3]);
    emit(t, false, {tri[z], p, b}, sg[(z + 2) % 3]);
    return;
  }
  // The lone node L on its side, then M and N: (L, p, q) and the quad (p, M, N, q).
  int l = 0;
  while (sg[l] == sg[(l + 1) % 3] || sg[l] == sg[(l + 2) % 3]) ++l;
  const int L = tri[l], M = tri[(l + 1) % 3], N = tri[(l + 2) % 3];
  const int p = cross(L, M), q = cross(N, L);
  emit(t, true, {L, p, q}, sg[l]);
  if ((s.nodes[N] - s.nodes[p]).squaredNorm() <= (s.nodes[q] - s.nodes[M]).squaredNorm()) {
    emit(t, false, {p, M, N}, -sg[l]);
    emit(t, false, {p, N, q}, -sg[l]);
  } else {
    emit(t, false, {p, M, q}, -sg[l]);
    emit(t, false, {M, N, q}, -sg[l]);
  }
}

}  // namespace

PlaneCut cut_region(Surface& s, const std::vector<int>& region, std::vector<std::pair<int, int>>& seams,
                    const std::vector<CutClearance>& clearance) {
  const Plane plane = cut_plane(s, region, clearance);
  const std::size_t nt = s.triangles.size();
  std::vector<char> in(nt, 0);
  for (int t : region) in[t] = 1;
  std::vector<double> d(s.nodes.size(), 0.0);
  for (int t : region)
    for (int n : s.triangles[t]) d[n] = (s.nodes[n] - plane.point).dot(plane.normal);
  // Snap: an end within kSnapShare of a crossing lies on the plane.
  std::vector<char> snap(s.nodes.size(), 0);
  for (int t : region)
    for (int k = 0; k < 3; ++k) {
      const int a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      if (sign_of(d[a]) * sign_of(d[b]) >= 0) continue;
      const double u = d[a] / (d[a] - d[b]);
      if (u < kSnapShare) snap[a] = 1;
      if (u > 1 - kSnapShare) snap[b] = 1;
    }
  for (std::size_t n = 0; n < snap.size(); ++n)
    if (snap[n]) d[n] = 0;

  PlaneCut out;
  out.side.assign(nt, 0);
  absl::flat_hash_map<std::uint64_t, int> crossing;  // node pair -> the node where the plane crosses it
  auto cross = [&](int a, int b) {
    auto [it, inserted] = crossing.try_emplace(pair_key(a, b), static_cast<int>(s.nodes.size()));
    if (inserted) {
      const int lo = std::min(a, b), hi = std::max(a, b);
      const double u = d[lo] / (d[lo] - d[hi]);
      s.nodes.push_back(s.nodes[lo] + u * (s.nodes[hi] - s.nodes[lo]));
      d.push_back(0.0);
    }
    return it->second;
  };
  Emitter emit{s, out};
  for (int t : region) {
    const std::array<int, 3> tri = s.triangles[t];
    const int sg[3] = {sign_of(d[tri[0]]), sign_of(d[tri[1]]), sign_of(d[tri[2]])};
    split_region_triangle(static_cast<std::size_t>(t), tri, sg, s, cross, emit);
  }
  // Other triangles on a crossed edge: a fan from the first crossing over
  // the triangle's corners and crossings (no three of a fan triangle collinear).
  for (std::size_t t = 0; t < nt; ++t) {
    if (in[t]) continue;
    const std::array<int, 3> tri = s.triangles[t];
    std::vector<int> polygon;
    int first = -1;
    for (int k = 0; k < 3; ++k) {
      polygon.push_back(tri[k]);
      const auto it = crossing.find(pair_key(tri[k], tri[(k + 1) % 3]));
      if (it == crossing.end()) continue;
      if (first < 0) first = static_cast<int>(polygon.size());
      polygon.push_back(it->second);
    }
    if (first < 0) continue;
    std::rotate(polygon.begin(), polygon.begin() + first, polygon.end());
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i) emit(t, i == 1, {polygon[0], polygon[i], polygon[i + 1]}, 0);
  }
  std::vector<std::pair<int, int>> halves;
  for (auto& [a, b] : seams) {
    const auto it = crossing.find(pair_key(a, b));
    if (it == crossing.end()) continue;
    halves.emplace_back(it->second, b);
    b = it->second;
  }
  seams.insert(seams.end(), halves.begin(), halves.end());
  for (int side : out.side) out.positive += side > 0, out.negative += side < 0;
  return out;
}

}  // namespace bicameral
