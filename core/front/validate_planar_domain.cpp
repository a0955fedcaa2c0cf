// File: validate_planar_domain.cpp
// Domain checks with exact predicates. Segment intersections are found with a
// uniform grid of buckets (cells about one mean segment long), so typical
// boundaries cost O(n) instead of O(n^2).
#include "core/front/validate_planar_domain.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "absl/strings/str_cat.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

constexpr double kMaxCoordinate = 1e100;

struct SegRef {
  int loop;
  int index;  // segment loop[index] -> loop[index + 1]
};

// q lies in the closed bounding box of segment [a, b] (exact comparisons).
bool in_box(const Vec2& a, const Vec2& b, const Vec2& q) {
  return std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= q.y() && q.y() <= std::max(a.y(), b.y());
}

// Closed segments [p1, p2] and [q1, q2] share at least one point.
bool segments_meet(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const Orientation o1 = orient2d(p1, p2, q1), o2 = orient2d(p1, p2, q2);
  const Orientation o3 = orient2d(q1, q2, p1), o4 = orient2d(q1, q2, p2);
  const auto opposite = [](Orientation a, Orientation b) {
    return (a == Orientation::kPositive && b == Orientation::kNegative) ||
           (a == Orientation::kNegative && b == Orientation::kPositive);
  };
  if (opposite(o1, o2) && opposite(o3, o4)) return true;
  if (o1 == Orientation::kZero && in_box(p1, p2, q1)) return true;
  if (o2 == Orientation::kZero && in_box(p1, p2, q2)) return true;
  if (o3 == Orientation::kZero && in_box(q1, q2, p1)) return true;
  if (o4 == Orientation::kZero && in_box(q1, q2, p2)) return true;
  return false;
}

// Consecutive segments [a, s] and [s, c] overlap beyond their shared point s.
bool adjacent_overlap(const Vec2& a, const Vec2& s, const Vec2& c) {
  if (orient2d(a, s, c) != Orientation::kZero) return false;
  return in_box(a, s, c) || in_box(s, c, a);
}

std::string seg_name(const SegRef& s) { return absl::StrCat("loop ", s.loop, " segment ", s.index); }

absl::Status check_indices(const PlanarDomain& d) {
  if (d.loops.empty()) return absl::InvalidArgumentError("the domain has no loop");
  for (std::size_t i = 0; i < d.points.size(); ++i) {
    if (!std::isfinite(d.points[i].x()) || !std::isfinite(d.points[i].y()))
      return absl::InvalidArgumentError(absl::StrCat("point ", i, " has a non-finite coordinate"));
    // The exact predicates need products that neither overflow nor underflow.
    if (d.points[i].cwiseAbs().maxCoeff() > kMaxCoordinate)
      return absl::InvalidArgumentError(absl::StrCat("point ", i, " has a coordinate beyond 1e100 in magnitude"));
  }
  std::vector<std::pair<int, int>> owner(d.points.size(), {-1, -1});
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const auto& loop = d.loops[l];
    if (loop.size() < 3)
      return absl::InvalidArgumentError(absl::StrCat("loop ", l, " has ", loop.size(), " points (at least 3 needed)"));
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const int p = loop[k];
      if (p < 0 || static_cast<std::size_t>(p) >= d.points.size())
        return absl::InvalidArgumentError(absl::StrCat("loop ", l, " segment ", k, ": point index ", p, " out of range"));
      if (owner[p].first >= 0)
        return absl::InvalidArgumentError(absl::StrCat("loop ", l, " segment ", k, " repeats point ", p,
                                                       " (already at loop ", owner[p].first, " segment ",
                                                       owner[p].second, ")"));
      owner[p] = {static_cast<int>(l), static_cast<int>(k)};
    }
  }
  // Distinct indices with identical coordinates.
  std::vector<int> order(d.points.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return d.points[a].x() < d.points[b].x() || (d.points[a].x() == d.points[b].x() && d.points[a].y() < d.points[b].y());
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int a = order[k - 1], b = order[k];
    if (d.points[a] != d.points[b]) continue;
    const auto where = [&](int p) {
      return owner[p].first >= 0 ? absl::StrCat("loop ", owner[p].first, " segment ", owner[p].second)
                                 : std::string("an interior point");
    };
    return absl::InvalidArgumentError(absl::StrCat("points ", std::min(a, b), " and ", std::max(a, b),
                                                   " coincide (", where(a), ", ", where(b), ")"));
  }
  return absl::OkStatus();
}

absl::Status check_intersections(const PlanarDomain& d) {
  std::vector<SegRef> segs;
  double xmin = INFINITY, ymin = INFINITY, xmax = -INFINITY, ymax = -INFINITY, total = 0;
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const auto& loop = d.loops[l];
    for (std::size_t k = 0; k < loop.size(); ++k) {
      segs.push_back({static_cast<int>(l), static_cast<int>(k)});
      const Vec2& a = d.points[loop[k]];
      const Vec2& b = d.points[loop[(k + 1) % loop.size()]];
      xmin = std::min(xmin, a.x()), xmax = std::max(xmax, a.x());
      ymin = std::min(ymin, a.y()), ymax = std::max(ymax, a.y());
      total += (b - a).norm();
    }
  }
  const auto ends = [&](const SegRef& s, Vec2* a, Vec2* b) {
    const auto& loop = d.loops[s.loop];
    *a = d.points[loop[s.index]];
    *b = d.points[loop[(s.index + 1) % loop.size()]];
  };
  // Grid: cells of about the mean segment length, at most 2048 per axis.
  const double mean = std::max(total / static_cast<double>(segs.size()), 1e-300);
  const double ex = std::max(xmax - xmin, mean), ey = std::max(ymax - ymin, mean);
  const int nx = static_cast<int>(std::clamp(std::ceil(ex / mean), 1.0, 2048.0));
  const int ny = static_cast<int>(std::clamp(std::ceil(ey / mean), 1.0, 2048.0));
  const auto cell = [&](double v, double lo, double extent, int n) {
    return std::clamp(static_cast<int>((v - lo) / extent * n), 0, n - 1);
  };
  // Only occupied cells are stored, as (cell, segment) pairs sorted by cell:
  // a boundary touches O(n) cells of the nx * ny grid, and allocating the
  // whole grid (1.5M buckets for a 100 x 100 plate at size 0.08) cost
  // hundreds of milliseconds.
  std::vector<std::pair<std::int64_t, int>> entries;
  entries.reserve(2 * segs.size());
  for (std::size_t s = 0; s < segs.size(); ++s) {
    Vec2 a, b;
    ends(segs[s], &a, &b);
    const int i0 = cell(std::min(a.x(), b.x()), xmin, ex, nx), i1 = cell(std::max(a.x(), b.x()), xmin, ex, nx);
    const int j0 = cell(std::min(a.y(), b.y()), ymin, ey, ny), j1 = cell(std::max(a.y(), b.y()), ymin, ey, ny);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) entries.emplace_back(static_cast<std::int64_t>(j) * nx + i, static_cast<int>(s));
  }
  std::sort(entries.begin(), entries.end());
  std::vector<int> bucket;
  for (std::size_t first = 0; first < entries.size();) {
    std::size_t last = first;
    bucket.clear();
    while (last < entries.size() && entries[last].first == entries[first].first) bucket.push_back(entries[last++].second);
    first = last;
    for (std::size_t x = 0; x < bucket.size(); ++x) {
      for (std::size_t y = x + 1; y < bucket.size(); ++y) {
        const SegRef& s = segs[bucket[x]];
        const SegRef& t = segs[bucket[y]];
        Vec2 a, b, c, e;
        ends(s, &a, &b);
        ends(t, &c, &e);
        const int n = static_cast<int>(d.loops[s.loop].size());
        bool hit;
        if (s.loop == t.loop && (t.index == (s.index + 1) % n)) {
          hit = adjacent_overlap(a, b, e);
        } else if (s.loop == t.loop && (s.index == (t.index + 1) % n)) {
          hit = adjacent_overlap(c, e, b);
        } else {
          hit = segments_meet(a, b, c, e);
        }
        if (hit) {
          const SegRef& lo = bucket[x] < bucket[y] ? s : t;
          const SegRef& hi = bucket[x] < bucket[y] ? t : s;
          const char* what = lo.loop == hi.loop ? " self-intersects: " : " intersects ";
          return absl::InvalidArgumentError(absl::StrCat(seg_name(lo), what, seg_name(hi)));
        }
      }
    }
  }
  return absl::OkStatus();
}

absl::Status check_orientation(const PlanarDomain& d) {
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const auto& loop = d.loops[l];
    const int n = static_cast<int>(loop.size());
    // At the lowest (then leftmost) vertex of a simple polygon the turn has
    // the polygon's orientation.
    int best = 0;
    for (int k = 1; k < n; ++k) {
      const Vec2& p = d.points[loop[k]];
      const Vec2& q = d.points[loop[best]];
      if (p.y() < q.y() || (p.y() == q.y() && p.x() < q.x())) best = k;
    }
    const Orientation o = orient2d(d.points[loop[(best + n - 1) % n]], d.points[loop[best]], d.points[loop[(best + 1) % n]]);
    if (o == Orientation::kZero)
      return absl::InvalidArgumentError(absl::StrCat("loop ", l, " segment ", best, ": the loop has zero area"));
    const bool want_ccw = l == 0;
    if ((o == Orientation::kPositive) != want_ccw)
      return absl::InvalidArgumentError(absl::StrCat("loop ", l, " segment ", best, ": the loop has the wrong orientation (",
                                                     want_ccw ? "the outer loop must be counter-clockwise)"
                                                              : "a hole must be clockwise)"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status validate_planar_domain(const PlanarDomain& domain) {
  absl::Status st = check_indices(domain);
  if (st.ok()) st = check_intersections(domain);
  if (st.ok()) st = check_orientation(domain);
  return st;
}

}  // namespace bicameral
