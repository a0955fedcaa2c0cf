// File: triangle_grid3.cpp
#include "core/flatten/triangle_grid3.h"

#include <algorithm>
#include <cmath>

namespace bicameral {
namespace {

constexpr int kKeyBits = 21;  // cells per axis < 2^21: three axes in one 64-bit key
constexpr int kMaxCellsPerAxis = (1 << kKeyBits) - 1;

}  // namespace

TriangleGrid3::TriangleGrid3(std::vector<Vec3> points, std::vector<std::array<int, 3>> triangles)
    : points_(std::move(points)), triangles_(std::move(triangles)) {
  if (triangles_.empty()) return;
  Eigen::AlignedBox3d box;
  double edge_sum = 0;
  for (const auto& t : triangles_)
    for (int k = 0; k < 3; ++k) {
      box.extend(points_[t[k]]);
      edge_sum += (points_[t[(k + 1) % 3]] - points_[t[k]]).norm();
    }
  origin_ = box.min();
  const double diagonal = box.diagonal().norm();
  // Twice the mean edge: a cell holds a handful of triangles, and a query on
  // the surface finds its nearest one within the first shell or two.
  cell_ = std::max({2.0 * edge_sum / (3.0 * static_cast<double>(triangles_.size())),
                    diagonal / kMaxCellsPerAxis, 1e-300});
  for (int a = 0; a < 3; ++a)
    extent_[a] = std::min(static_cast<int>(box.sizes()[a] / cell_) + 1, kMaxCellsPerAxis);

  std::vector<std::pair<std::uint64_t, int>> entries;
  entries.reserve(4 * triangles_.size());
  for (int t = 0; t < static_cast<int>(triangles_.size()); ++t) {
    Eigen::AlignedBox3d tb;
    for (int n : triangles_[t]) tb.extend(points_[n]);
    Cell lo = cell_of(tb.min()), hi = cell_of(tb.max());
    for (int a = 0; a < 3; ++a) lo[a] = std::clamp(lo[a], 0, extent_[a] - 1), hi[a] = std::clamp(hi[a], 0, extent_[a] - 1);
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) entries.emplace_back(key({x, y, z}), t);
  }
  std::sort(entries.begin(), entries.end());
  items_.resize(entries.size());
  for (std::size_t i = 0, j = 0; i < entries.size(); i = j) {
    for (j = i; j < entries.size() && entries[j].first == entries[i].first; ++j) items_[j] = entries[j].second;
    cells_.emplace(entries[i].first, std::make_pair(static_cast<int>(i), static_cast<int>(j)));
  }
}

TriangleGrid3::Cell TriangleGrid3::cell_of(const Vec3& p) const {
  Cell c;
  for (int a = 0; a < 3; ++a) {
    double x = std::floor((p[a] - origin_[a]) / cell_);
    if (std::isnan(x)) x = 0;
    // Far outside the grid the exact cell does not matter, only that the
    // shell search still covers the grid: clamp to a few extents away.
    c[a] = static_cast<int>(std::clamp(x, -2.0 * extent_[a] - 2, 3.0 * extent_[a] + 2));
  }
  return c;
}

std::uint64_t TriangleGrid3::key(const Cell& c) {
  return static_cast<std::uint64_t>(c[0]) | static_cast<std::uint64_t>(c[1]) << kKeyBits |
         static_cast<std::uint64_t>(c[2]) << (2 * kKeyBits);
}

void TriangleGrid3::scan_cell(const Cell& c, const Vec3& p, Hit& best) const {
  for (int a = 0; a < 3; ++a)
    if (c[a] < 0 || c[a] >= extent_[a]) return;
  const auto it = cells_.find(key(c));
  if (it == cells_.end()) return;
  for (int i = it->second.first; i < it->second.second; ++i) {
    const auto& t = triangles_[items_[i]];
    const ClosestPoint cp = closest_point_on_triangle(p, points_[t[0]], points_[t[1]], points_[t[2]]);
    const double d = (p - cp.point).norm();
    if (best.triangle < 0 || d < best.distance) best = {items_[i], cp, d};
  }
}

TriangleGrid3::Hit TriangleGrid3::nearest(const Vec3& p) const {
  Hit best;
  if (triangles_.empty()) return best;
  const Cell c = cell_of(p);
  // Shells closer than the grid's own box are empty: start at the first one
  // that meets it, and visit only the part of each shell inside the grid.
  int first_shell = 0, last_shell = 0;
  for (int a = 0; a < 3; ++a) {
    first_shell = std::max({first_shell, -c[a], c[a] - (extent_[a] - 1)});
    last_shell = std::max({last_shell, c[a], extent_[a] - 1 - c[a]});
  }
  // p's distance to the nearest face of its own cell (0 if p lies outside
  // it, as far from the grid, where the cell is clamped).
  double margin = INFINITY;
  for (int a = 0; a < 3; ++a) {
    const double low = p[a] - (origin_[a] + c[a] * cell_);
    margin = std::min({margin, low, cell_ - low});
  }
  if (!(margin > 0)) margin = 0;
  auto lo = [&](int a, int k) { return std::max(-k, -c[a]); };
  auto hi = [&](int a, int k) { return std::min(k, extent_[a] - 1 - c[a]); };
  for (int k = first_shell; k <= last_shell; ++k) {
    // The cells at Chebyshev distance exactly k from c.
    for (int dz = lo(2, k); dz <= hi(2, k); ++dz)
      for (int dy = lo(1, k); dy <= hi(1, k); ++dy) {
        if (std::abs(dz) == k || std::abs(dy) == k) {
          for (int dx = lo(0, k); dx <= hi(0, k); ++dx) scan_cell({c[0] + dx, c[1] + dy, c[2] + dz}, p, best);
        } else {
          if (-k >= lo(0, k)) scan_cell({c[0] - k, c[1] + dy, c[2] + dz}, p, best);
          if (k > 0 && k <= hi(0, k)) scan_cell({c[0] + k, c[1] + dy, c[2] + dz}, p, best);
        }
      }
    // A triangle in no cell scanned so far lies outside the cube of shells
    // 0..k, which is k cells plus p's margin inside its own cell away.
    if (best.triangle >= 0 && best.distance <= k * cell_ + margin) break;
  }
  return best;
}

}  // namespace bicameral
