// File: check_embedding.cpp
// Orientation of every real triangle, then the loop segments pairwise
// within the cells of a uniform grid (each pair tested in one cell only).
#include "core/flatten/check_embedding.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/geom/predicates.h"

namespace bicameral {
namespace {

struct Segment {
  int a, b;  // disc nodes
};

// Whether closed segments ab and cd share a point (exact).
bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int o1 = static_cast<int>(orient2d(a, b, c)), o2 = static_cast<int>(orient2d(a, b, d));
  const int o3 = static_cast<int>(orient2d(c, d, a)), o4 = static_cast<int>(orient2d(c, d, b));
  if (o1 == 0 && o2 == 0 && o3 == 0 && o4 == 0) {  // collinear: do the extents overlap?
    for (int axis = 0; axis < 2; ++axis)
      if (std::max(a[axis], b[axis]) < std::min(c[axis], d[axis]) ||
          std::max(c[axis], d[axis]) < std::min(a[axis], b[axis]))
        return false;
    return true;
  }
  return o1 * o2 <= 0 && o3 * o4 <= 0;
}

struct SegmentGrid {
  Vec2 origin;
  double cell = 1;
  int nx = 1, ny = 1;
  std::vector<int> start;  // CSR: cell c holds items[start[c] .. start[c+1])
  std::vector<int> items;

  // Clamped in floating point first: casting a huge value to int is undefined.
  int ix(double x) const { return static_cast<int>(std::clamp(std::floor((x - origin.x()) / cell), 0.0, nx - 1.0)); }
  int iy(double y) const { return static_cast<int>(std::clamp(std::floor((y - origin.y()) / cell), 0.0, ny - 1.0)); }
};

SegmentGrid build_grid(const std::vector<Vec2>& uv, const std::vector<Segment>& segs) {
  Eigen::AlignedBox2d box;
  for (const Segment& s : segs) box.extend(uv[s.a]), box.extend(uv[s.b]);
  SegmentGrid g;
  g.origin = box.min();
  const Vec2 size = box.sizes();
  const double n = static_cast<double>(segs.size());
  g.cell = std::max({std::sqrt(size.x() * size.y() / n), size.maxCoeff() / n, 1e-300});
  g.nx = std::clamp(static_cast<int>(size.x() / g.cell) + 1, 1, static_cast<int>(segs.size()));
  g.ny = std::clamp(static_cast<int>(size.y() / g.cell) + 1, 1, static_cast<int>(segs.size()));
  auto for_cells = [&](const Segment& s, auto&& visit) {
    const Vec2 &p = uv[s.a], &q = uv[s.b];
    for (int y = g.iy(std::min(p.y(), q.y())); y <= g.iy(std::max(p.y(), q.y())); ++y)
      for (int x = g.ix(std::min(p.x(), q.x())); x <= g.ix(std::max(p.x(), q.x())); ++x) visit(y * g.nx + x);
  };
  g.start.assign(static_cast<std::size_t>(g.nx) * g.ny + 1, 0);
  for (const Segment& s : segs) for_cells(s, [&](int c) { ++g.start[c + 1]; });
  for (std::size_t c = 1; c < g.start.size(); ++c) g.start[c] += g.start[c - 1];
  g.items.resize(g.start.back());
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (std::size_t i = 0; i < segs.size(); ++i) for_cells(segs[i], [&](int c) { g.items[fill[c]++] = static_cast<int>(i); });
  return g;
}

std::size_t count_crossings(const std::vector<Vec2>& uv, const std::vector<Segment>& segs) {
  if (segs.size() < 2) return 0;
  const SegmentGrid g = build_grid(uv, segs);
  std::size_t crossings = 0;
  for (int c = 0; c + 1 < static_cast<int>(g.start.size()); ++c) {
    for (int i = g.start[c]; i < g.start[c + 1]; ++i)
      for (int j = i + 1; j < g.start[c + 1]; ++j) {
        const Segment &s = segs[g.items[i]], &t = segs[g.items[j]];
        if (s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b) continue;  // neighbours meet at their node
        // Test the pair only in the cell holding the low corner of the
        // overlap of their boxes, so that each pair counts once.
        const double lx = std::max(std::min(uv[s.a].x(), uv[s.b].x()), std::min(uv[t.a].x(), uv[t.b].x()));
        const double ly = std::max(std::min(uv[s.a].y(), uv[s.b].y()), std::min(uv[t.a].y(), uv[t.b].y()));
        if (g.iy(ly) * g.nx + g.ix(lx) != c) continue;
        crossings += segments_meet(uv[s.a], uv[s.b], uv[t.a], uv[t.b]);
      }
  }
  return crossings;
}

}  // namespace

EmbeddingCheck check_embedding(const std::vector<Vec2>& uv, const FaceDisc& disc) {
  EmbeddingCheck out;
  for (std::size_t t = 0; t < disc.real_triangles; ++t) {
    const auto& tri = disc.triangles[t];
    out.flipped += orient2d(uv[tri[0]], uv[tri[1]], uv[tri[2]]) != Orientation::kPositive;
  }
  std::vector<Segment> segs;
  auto add_loop = [&](const std::vector<int>& loop) {
    for (std::size_t i = 0; i < loop.size(); ++i) segs.push_back({loop[i], loop[(i + 1) % loop.size()]});
  };
  add_loop(disc.outer_loop);
  for (const auto& hole : disc.holes) add_loop(hole);
  out.boundary_crossings = count_crossings(uv, segs);
  return out;
}

}  // namespace bicameral
