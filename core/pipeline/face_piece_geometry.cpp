// File: face_piece_geometry.cpp
#include "core/pipeline/face_piece_geometry.h"

#include <algorithm>
#include <cmath>

#include "core/geom/predicates.h"

namespace bicameral {
namespace {

// The x of every crossing of the rows y_j = y0 + (j + 0.5) cell, j0 <= j <= j1,
// by the loops, each row sorted: the spans between pairs are inside (outer
// loop and holes alike, by parity). One pass over the segments, each adding
// itself to the rows it spans: the per-row scan cost rows x segments, a
// large share of the cutting on a face of millions of elements. Crossing
// test and x are line_crossings', so both agree on every row.
std::vector<std::vector<double>> row_spans(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& loops,
                                           double y0, double cell, int j0, int j1) {
  std::vector<std::vector<double>> rows(static_cast<std::size_t>(std::max(0, j1 - j0 + 1)));
  if (rows.empty()) return rows;
  auto row_y = [&](int j) { return y0 + (j + 0.5) * cell; };
  for (const auto& loop : loops) {
    const std::size_t n = loop.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2& p = points[loop[i]];
      const Vec2& q = points[loop[(i + 1) % n]];
      const double ylo = std::min(p.y(), q.y()), yhi = std::max(p.y(), q.y());
      // Rows near [ylo, yhi] by rounding, then the exact test of line_crossings.
      const int first = std::max(j0, static_cast<int>(std::floor((ylo - y0) / cell - 0.5)) - 1);
      const int last = std::min(j1, static_cast<int>(std::ceil((yhi - y0) / cell - 0.5)) + 1);
      for (int j = first; j <= last; ++j) {
        const double c = row_y(j);
        if ((p.y() < c) == (q.y() < c)) continue;
        const double t = (c - p.y()) / (q.y() - p.y());
        rows[static_cast<std::size_t>(j - j0)].push_back(p.x() + t * (q.x() - p.x()));
      }
    }
  }
  for (auto& x : rows) std::sort(x.begin(), x.end());
  return rows;
}

constexpr double kTriangleArea = 0.4330127018922193;  // sqrt(3) / 4

}  // namespace

std::vector<Crossing> line_crossings(const std::vector<Vec2>& points, const std::vector<int>& loop, int axis,
                                     double c) {
  std::vector<Crossing> out;
  const int other = 1 - axis;
  const int n = static_cast<int>(loop.size());
  for (int i = 0; i < n; ++i) {
    const Vec2& p = points[loop[i]];
    const Vec2& q = points[loop[(i + 1) % n]];
    if ((p[axis] < c) == (q[axis] < c)) continue;
    const double t = (c - p[axis]) / (q[axis] - p[axis]);
    out.push_back({p[other] + t * (q[other] - p[other]), i});
  }
  std::sort(out.begin(), out.end(), [](const Crossing& a, const Crossing& b) { return a.coord < b.coord; });
  return out;
}

DensityGrid density_grid(const std::vector<Vec2>& points, const std::vector<std::vector<int>>& loops,
                         const SizeField2& size, int cells) {
  DensityGrid g;
  Vec2 lo = points[loops[0][0]], hi = lo;
  for (int v : loops[0]) lo = lo.cwiseMin(points[v]), hi = hi.cwiseMax(points[v]);
  g.cell = std::max((hi - lo).maxCoeff() / cells, 1e-300);
  g.lo = lo;
  g.nx = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / g.cell)));
  g.ny = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / g.cell)));
  g.weight.assign(static_cast<std::size_t>(g.nx) * g.ny, 0.0);
  const std::vector<std::vector<double>> spans = row_spans(points, loops, lo.y(), g.cell, 0, g.ny - 1);
  for (int j = 0; j < g.ny; ++j) {
    const double y = lo.y() + (j + 0.5) * g.cell;
    const std::vector<double>& x = spans[static_cast<std::size_t>(j)];
    for (std::size_t s = 0; s + 1 < x.size(); s += 2) {
      const int i0 = std::max(0, static_cast<int>(std::ceil((x[s] - lo.x()) / g.cell - 0.5)));
      const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((x[s + 1] - lo.x()) / g.cell - 0.5)));
      for (int i = i0; i <= i1; ++i) {
        const double h = size.size_at(Vec2(lo.x() + (i + 0.5) * g.cell, y));
        if (h > 0 && std::isfinite(h))
          g.weight[static_cast<std::size_t>(j) * g.nx + i] = g.cell * g.cell / (kTriangleArea * h * h);
      }
    }
  }
  return g;
}

Profile part_profile(const DensityGrid& g, const std::vector<Vec2>& points, const std::vector<std::vector<int>>& loops,
                     double fraction, int axis) {
  Profile out;
  Vec2 lo = points[loops[0][0]], hi = lo;
  for (int v : loops[0]) lo = lo.cwiseMin(points[v]), hi = hi.cwiseMax(points[v]);
  out.axis = axis >= 0 ? axis : (hi.x() - lo.x() >= hi.y() - lo.y() ? 0 : 1);
  out.lo = lo[out.axis], out.hi = hi[out.axis];
  std::vector<double> along(out.axis == 0 ? g.nx : g.ny, 0.0);
  const int j0 = std::max(0, static_cast<int>(std::floor((lo.y() - g.lo.y()) / g.cell)));
  const int j1 = std::min(g.ny - 1, static_cast<int>(std::ceil((hi.y() - g.lo.y()) / g.cell)));
  const std::vector<std::vector<double>> spans = row_spans(points, loops, g.lo.y(), g.cell, j0, j1);
  for (int j = j0; j <= j1; ++j) {
    const std::vector<double>& x = spans[static_cast<std::size_t>(j - j0)];
    for (std::size_t s = 0; s + 1 < x.size(); s += 2) {
      const int i0 = std::max(0, static_cast<int>(std::ceil((x[s] - g.lo.x()) / g.cell - 0.5)));
      const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((x[s + 1] - g.lo.x()) / g.cell - 0.5)));
      for (int i = i0; i <= i1; ++i) {
        const double w = g.weight[static_cast<std::size_t>(j) * g.nx + i];
        out.total += w;
        along[out.axis == 0 ? i : j] += w;
      }
    }
  }
  // The balanced line: where the running sum along the axis passes the fraction.
  const double origin = g.lo[out.axis], share = fraction * out.total;
  out.balanced = out.lo + fraction * (out.hi - out.lo);
  double run = 0;
  for (std::size_t k = 0; k < along.size(); ++k) {
    if (run + along[k] >= share && along[k] > 0) {
      out.balanced = origin + g.cell * (k + (share - run) / along[k]);
      break;
    }
    run += along[k];
  }
  return out;
}

bool meets_boundary_well(const std::vector<Vec2>& points, const std::vector<int>& outer, int pos, const Vec2& to) {
  const int n = static_cast<int>(outer.size());
  const Vec2& a = points[outer[pos]];
  const Vec2 next = points[outer[(pos + 1) % n]] - a, prev = points[outer[(pos + n - 1) % n]] - a, u = to - a;
  // Counter-clockwise angles from the outgoing segment: the interior wedge
  // runs from it to the incoming one.
  auto angle_from_next = [&](const Vec2& w) {
    const double t = std::atan2(next.x() * w.y() - next.y() * w.x(), next.dot(w));
    return t < 0 ? t + 2 * M_PI : t;
  };
  const double wedge = angle_from_next(prev), at = angle_from_next(u);
  constexpr double kMin = M_PI / 4;
  return at >= kMin && wedge - at >= kMin;
}

bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q) {
  auto in_box = [](const Vec2& s, const Vec2& t, const Vec2& r) {
    return std::min(s.x(), t.x()) <= r.x() && r.x() <= std::max(s.x(), t.x()) && std::min(s.y(), t.y()) <= r.y() &&
           r.y() <= std::max(s.y(), t.y());
  };
  if (std::max(a.x(), b.x()) < std::min(p.x(), q.x()) || std::max(p.x(), q.x()) < std::min(a.x(), b.x()) ||
      std::max(a.y(), b.y()) < std::min(p.y(), q.y()) || std::max(p.y(), q.y()) < std::min(a.y(), b.y()))
    return false;
  const Orientation o1 = orient2d(a, b, p), o2 = orient2d(a, b, q);
  const Orientation o3 = orient2d(p, q, a), o4 = orient2d(p, q, b);
  auto opposite = [](Orientation x, Orientation y) {
    return (x == Orientation::kPositive && y == Orientation::kNegative) ||
           (x == Orientation::kNegative && y == Orientation::kPositive);
  };
  if (opposite(o1, o2) && opposite(o3, o4)) return true;
  return (o1 == Orientation::kZero && in_box(a, b, p)) || (o2 == Orientation::kZero && in_box(a, b, q)) ||
         (o3 == Orientation::kZero && in_box(p, q, a)) || (o4 == Orientation::kZero && in_box(p, q, b));
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

bool inside_loop(const std::vector<Vec2>& points, const std::vector<int>& loop, const Vec2& q) {
  int w = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = points[loop[i]];
    const Vec2& b = points[loop[(i + 1) % loop.size()]];
    if (a.y() <= q.y() && b.y() > q.y() && orient2d(a, b, q) == Orientation::kPositive) ++w;
    if (b.y() <= q.y() && a.y() > q.y() && orient2d(a, b, q) == Orientation::kNegative) --w;
  }
  return w != 0;
}

std::vector<std::vector<int>> walk_cut_loops(const std::vector<int>& outer, const std::vector<Chord>& chords) {
  const int n = static_cast<int>(outer.size());
  // At each chord end: the chord, and whether this end is its a.
  std::vector<int> chord_at(n, -1);
  std::vector<char> at_a(n, 0);
  for (std::size_t k = 0; k < chords.size(); ++k) {
    chord_at[chords[k].a_pos] = static_cast<int>(k), at_a[chords[k].a_pos] = 1;
    chord_at[chords[k].b_pos] = static_cast<int>(k);
  }
  std::vector<char> done(n, 0);  // outer segment i (outer[i] -> outer[i + 1]) walked
  std::vector<std::vector<int>> out;
  for (int s = 0; s < n; ++s) {
    if (done[s]) continue;
    std::vector<int> loop;
    int p = s;
    for (int guard = 0; guard <= 2 * n; ++guard) {
      loop.push_back(outer[p]);
      done[p] = 1;
      const int q = (p + 1) % n;
      if (chord_at[q] >= 0) {
        // Arrived at a chord's end along the loop: the part on the left
        // turns onto the chord (it lies between the loop's two segments).
        const Chord& c = chords[chord_at[q]];
        loop.push_back(outer[q]);
        if (at_a[q]) {
          loop.insert(loop.end(), c.interior.begin(), c.interior.end());
          p = c.b_pos;
        } else {
          loop.insert(loop.end(), c.interior.rbegin(), c.interior.rend());
          p = c.a_pos;
        }
      } else {
        p = q;
      }
      if (p == s) break;
    }
    out.push_back(std::move(loop));
  }
  return out;
}

}  // namespace bicameral
