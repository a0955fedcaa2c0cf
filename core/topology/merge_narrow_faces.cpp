// File: merge_narrow_faces.cpp
// The width test on a sparse grid of boundary points, then a union-find over
// the narrow regions and their longest-shared neighbours.
#include "core/topology/merge_narrow_faces.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "absl/container/flat_hash_map.h"

namespace bicameral {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Cells of the boundary grid: no more than this many per region.
constexpr double kMaxCells = 4e6;

double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

// Boundary segments of a triangle set: edges only one of its triangles uses.
std::vector<std::pair<int, int>> boundary_segments(const Surface& s, const TriangleAdjacency& adj,
                                                   const std::vector<int>& triangles, const std::vector<char>& in) {
  std::vector<std::pair<int, int>> out;
  for (int t : triangles)
    for (int k = 0; k < 3; ++k) {
      int uses = 0;
      for (const auto& use : adj.edges()[adj.edge_of(t, k)].uses) uses += in[use.triangle];
      if (uses == 1) out.emplace_back(s.triangles[t][k], s.triangles[t][(k + 1) % 3]);
    }
  return out;
}

// Segments in the cells of points sampled along them (spacing under half a cell).
class SegmentGrid {
 public:
  SegmentGrid(const Surface& s, const std::vector<std::pair<int, int>>& segments, double cell)
      : s_(s), segments_(segments), cell_(cell) {
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const Vec3 &a = s.nodes[segments[i].first], &b = s.nodes[segments[i].second];
      const int steps = 1 + static_cast<int>(std::ceil(2 * (b - a).norm() / cell));
      std::uint64_t last = 0;
      for (int k = 0; k <= steps; ++k) {
        const std::uint64_t key = key_of(a + (b - a) * (static_cast<double>(k) / steps));
        if (k > 0 && key == last) continue;
        auto& list = cells_[key];
        if (list.empty() || list.back() != static_cast<int>(i)) list.push_back(static_cast<int>(i));
        last = key;
      }
    }
  }

  // Whether a segment passes within r of p.
  bool within(const Vec3& p, double r) const {
    const double reach = r + cell_;
    const Eigen::Vector3i lo = cell_of(p - Vec3::Constant(reach)), hi = cell_of(p + Vec3::Constant(reach));
    for (int i = lo.x(); i <= hi.x(); ++i)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int k = lo.z(); k <= hi.z(); ++k) {
          const auto it = cells_.find(pack(i, j, k));
          if (it == cells_.end()) continue;
          for (int g : it->second)
            if (segment_distance(p, s_.nodes[segments_[g].first], s_.nodes[segments_[g].second]) <= r) return true;
        }
    return false;
  }

 private:
  Eigen::Vector3i cell_of(const Vec3& p) const {
    return Eigen::Vector3i(static_cast<int>(std::floor(p.x() / cell_)), static_cast<int>(std::floor(p.y() / cell_)),
                           static_cast<int>(std::floor(p.z() / cell_)));
  }
  static std::uint64_t pack(int i, int j, int k) {
    auto u = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v) & 0x1fffffu); };
    return (u(i) << 42) | (u(j) << 21) | u(k);
  }
  std::uint64_t key_of(const Vec3& p) const {
    const Eigen::Vector3i c = cell_of(p);
    return pack(c.x(), c.y(), c.z());
  }

  const Surface& s_;
  const std::vector<std::pair<int, int>>& segments_;
  double cell_;
  absl::flat_hash_map<std::uint64_t, std::vector<int>> cells_;
};

int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace

bool narrower_than(const Surface& s, const TriangleAdjacency& adj, const std::vector<int>& triangles,
                   double tolerance) {
  if (!(tolerance > 0) || triangles.empty()) return false;
  std::vector<char> in(s.triangles.size(), 0);
  for (int t : triangles) in[t] = 1;
  const std::vector<std::pair<int, int>> segments = boundary_segments(s, adj, triangles, in);
  if (segments.empty()) return false;  // closed: no width
  double area = 0, length = 0;
  for (int t : triangles) {
    const auto& tri = s.triangles[t];
    area += 0.5 * (s.nodes[tri[1]] - s.nodes[tri[0]]).cross(s.nodes[tri[2]] - s.nodes[tri[0]]).norm();
  }
  for (const auto& [a, b] : segments) length += (s.nodes[b] - s.nodes[a]).norm();
  const double r = 0.5 * tolerance;
  // Every point within r of the boundary bounds the area by about r per unit
  // of boundary (more at reflex corners: the margin); wider regions stop here.
  if (area > 2 * r * length + kPi * r * r) return false;
  const SegmentGrid grid(s, segments, std::max(r, length / kMaxCells));
  for (int t : triangles) {
    const auto& tri = s.triangles[t];
    const Vec3 &a = s.nodes[tri[0]], &b = s.nodes[tri[1]], &c = s.nodes[tri[2]];
    for (const Vec3& p : {Vec3((a + b + c) / 3.0), Vec3(0.5 * (a + b)), Vec3(0.5 * (b + c)), Vec3(0.5 * (c + a)), a})
      if (!grid.within(p, r)) return false;
  }
  return true;
}

std::vector<int> merge_narrow_regions(const Surface& s, const TriangleAdjacency& adj, const FaceRegions& regions,
                                      double tolerance) {
  const int n = static_cast<int>(regions.count());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  if (!(tolerance > 0)) return parent;
  std::vector<std::vector<int>> members = region_triangles(regions.region_of_triangle, regions.count());
  std::vector<char> narrow(n, 0);
  bool any = false;
  for (int r = 0; r < n; ++r) any |= (narrow[r] = narrower_than(s, adj, members[r], tolerance)) != 0;
  if (!any) return parent;
  // Boundary length each pair of regions shares.
  absl::flat_hash_map<std::uint64_t, double> shared;
  for (const auto& edge : adj.edges()) {
    if (edge.uses.size() != 2) continue;
    const int p = regions.region_of_triangle[edge.uses[0].triangle], q = regions.region_of_triangle[edge.uses[1].triangle];
    if (p == q) continue;
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(p, q)) << 32) | static_cast<std::uint32_t>(std::max(p, q));
    shared[key] += (s.nodes[edge.b] - s.nodes[edge.a]).norm();
  }
  std::vector<std::vector<std::pair<double, int>>> neighbours(n);
  for (const auto& [key, length] : shared) {
    const int p = static_cast<int>(key >> 32), q = static_cast<int>(key & 0xffffffffu);
    neighbours[p].emplace_back(length, q);
    neighbours[q].emplace_back(length, p);
  }
  for (int r = 0; r < n; ++r) {
    if (!narrow[r]) continue;
    auto& options = neighbours[r];
    std::sort(options.begin(), options.end(),
              [](const auto& x, const auto& y) { return x.first != y.first ? x.first > y.first : x.second < y.second; });
    for (const auto& [length, q] : options) {
      const int a = find_root(parent, r), b = find_root(parent, q);
      if (a == b) continue;
      std::vector<int> joined = members[a];
      joined.insert(joined.end(), members[b].begin(), members[b].end());
      if (!region_shape(s, adj, joined).flattens()) continue;
      const int root = std::min(a, b), other = std::max(a, b);
      parent[other] = root;
      members[root] = std::move(joined);
      members[other].clear();
      break;
    }
  }
  std::vector<int> out(n);
  for (int r = 0; r < n; ++r) out[r] = find_root(parent, r);
  return out;
}

}  // namespace bicameral
