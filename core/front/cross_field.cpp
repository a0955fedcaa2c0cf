// File: cross_field.cpp
#include "core/front/cross_field.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bicameral {
namespace {

// A direction folded into [0°, 90°): the crosses of d, -d and d turned by
// 90° are one cross.
Vec2 fold(const Vec2& d) {
  double a = std::atan2(d.y(), d.x());
  const double quarter = 0.5 * M_PI;
  a = std::fmod(a, quarter);
  if (a < 0) a += quarter;
  return Vec2(std::cos(a), std::sin(a));
}

double distance_sq(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

}  // namespace

CrossField2::CrossField2(const PlanarDomain& domain) {
  double total = 0;
  Vec2 lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
  for (const auto& loop : domain.loops) {
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const Vec2& a = domain.points[loop[i]];
      const Vec2& b = domain.points[loop[(i + 1) % loop.size()]];
      if (!((b - a).squaredNorm() > 0)) continue;
      segments_.push_back({a, b, fold(b - a)});
      total += (b - a).norm();
      lo = lo.cwiseMin(a.cwiseMin(b));
      hi = hi.cwiseMax(a.cwiseMax(b));
    }
  }
  if (segments_.empty()) return;
  lo_ = lo;
  // About one segment per cell along the boundary; at most 1024 cells a side.
  cell_ = std::max({total / segments_.size(), (hi - lo).maxCoeff() / 1024, 1e-300});
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell_)) + 1);
  // Each segment goes into the cells of its bounding box (segments are about
  // one cell long, so this is a few cells each).
  std::vector<std::pair<int, int>> entries;  // (cell, segment)
  for (int s = 0; s < static_cast<int>(segments_.size()); ++s) {
    const Segment& g = segments_[s];
    const int x0 = cell_of(std::min(g.a.x(), g.b.x()), lo_.x(), nx_), x1 = cell_of(std::max(g.a.x(), g.b.x()), lo_.x(), nx_);
    const int y0 = cell_of(std::min(g.a.y(), g.b.y()), lo_.y(), ny_), y1 = cell_of(std::max(g.a.y(), g.b.y()), lo_.y(), ny_);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) entries.push_back({y * nx_ + x, s});
  }
  cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  for (const auto& e : entries) ++cell_start_[e.first + 1];
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_segments_.resize(entries.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (const auto& e : entries) cell_segments_[fill[e.first]++] = e.second;
}

int CrossField2::cell_of(double x, double lo, int n) const {
  const double c = std::floor((x - lo) / cell_);
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(n - 1)));
}

Vec2 CrossField2::axis_at(const Vec2& p) const {
  if (segments_.empty()) return Vec2(1, 0);
  const int cx = cell_of(p.x(), lo_.x(), nx_), cy = cell_of(p.y(), lo_.y(), ny_);
  double best = std::numeric_limits<double>::infinity();
  int best_segment = 0;
  // Rings of cells around p's cell, until the nearest segment found is
  // nearer than any cell of the next ring can be; the grid bounds the rings.
  const int rings = std::max(nx_, ny_);
  for (int r = 0; r <= rings; ++r) {
    for (int y = cy - r; y <= cy + r; ++y) {
      if (y < 0 || y >= ny_) continue;
      const bool edge_row = y == cy - r || y == cy + r;
      for (int x = cx - r; x <= cx + r; x += (edge_row ? 1 : 2 * r)) {
        if (x >= 0 && x < nx_) {
          const int c = y * nx_ + x;
          for (int k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
            const Segment& g = segments_[cell_segments_[k]];
            const double d = distance_sq(p, g.a, g.b);
            if (d < best) best = d, best_segment = cell_segments_[k];
          }
        }
        if (r == 0) break;
      }
    }
    // Every cell of ring r + 1 is at least r cells away from p.
    if (best < INFINITY && std::sqrt(best) <= r * cell_) break;
  }
  return segments_[best_segment].axis;
}

}  // namespace bicameral
