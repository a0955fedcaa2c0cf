// File: validate_planar_domain.cpp
// Domain checks with exact predicates. Segment intersections are found by a
// sweep line in O(n log n).
#include "core/front/validate_planar_domain.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <set>

#include "absl/strings/str_cat.h"
#include "core/geom/predicates.h"
#include "core/mesh/sort_polling.h"
#include "core/mesh/status_macros.h"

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

absl::Status check_indices(const PlanarDomain& d, const CancelToken* cancel) {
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
  BICAMERAL_RETURN_IF_ERROR(sort_polling(
      order.begin(), order.end(),
      [&](int a, int b) {
        return d.points[a].x() < d.points[b].x() ||
               (d.points[a].x() == d.points[b].x() && d.points[a].y() < d.points[b].y());
      },
      cancel));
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

// Shamos-Hoey: the segments' ends are swept in (x, y) order, the segments
// the sweep line crosses are kept ordered from below, and every pair that
// becomes neighbours in that order is tested. The first crossing, touch or
// overlap is found in O(n log n) whatever the shape; a grid of buckets goes
// quadratic when one far-off point stretches the box (the whole boundary in
// one cell). With exact orientations the order is exact up to the first
// intersection, which is found before the sweep passes it.
class IntersectionSweep {
 public:
  explicit IntersectionSweep(const PlanarDomain& d) : d_(d) {
    for (std::size_t l = 0; l < d.loops.size(); ++l)
      for (std::size_t k = 0; k < d.loops[l].size(); ++k) {
        segs_.push_back({static_cast<int>(l), static_cast<int>(k)});
        Vec2 a = d.points[d.loops[l][k]], b = d.points[d.loops[l][(k + 1) % d.loops[l].size()]];
        if (lex_less(b, a)) std::swap(a, b);
        lo_.push_back(a);
        hi_.push_back(b);
      }
  }

  absl::Status run(const CancelToken* cancel) {
    const int n = static_cast<int>(segs_.size());
    // Event 2s starts segment s, 2s + 1 ends it; at one point, ends first.
    std::vector<int> events(2 * static_cast<std::size_t>(n));
    std::iota(events.begin(), events.end(), 0);
    const auto point = [&](int e) -> const Vec2& { return e % 2 ? hi_[e / 2] : lo_[e / 2]; };
    BICAMERAL_RETURN_IF_ERROR(sort_polling(
        events.begin(), events.end(),
        [&](int a, int b) {
          if (point(a) != point(b)) return lex_less(point(a), point(b));
          return a % 2 > b % 2;
        },
        cancel));
    std::set<int, Below> active(Below{this});
    std::vector<std::set<int, Below>::iterator> where(static_cast<std::size_t>(n), active.end());
    for (std::size_t k = 0; k < events.size(); ++k) {
      if (cancel && k % 4096 == 0) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      const int s = events[k] / 2;
      if (events[k] % 2) {
        const auto it = where[s];
        const auto above = std::next(it);
        if (it != active.begin() && above != active.end() && meet(*std::prev(it), *above))
          return report(*std::prev(it), *above);
        active.erase(it);
        continue;
      }
      const auto it = active.insert(s).first;
      if (touch_a_ >= 0) return report(touch_a_, touch_b_);
      where[s] = it;
      if (it != active.begin() && meet(*std::prev(it), s)) return report(*std::prev(it), s);
      if (std::next(it) != active.end() && meet(s, *std::next(it))) return report(s, *std::next(it));
    }
    return absl::OkStatus();
  }

 private:
  struct Below {
    const IntersectionSweep* sweep;
    bool operator()(int a, int b) const { return sweep->below(a, b); }
  };

  static bool lex_less(const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  }

  // Segment a lies below segment b where the sweep line crosses both. Only
  // called for segments the sweep line crosses; an end of one lying on the
  // other is an intersection, noted for run() to report.
  bool below(int a, int b) const {
    if (a == b) return false;
    if (lo_[a] == lo_[b]) {  // neighbours in a loop, leaving their common point: by their other ends
      const Orientation o = orient2d(lo_[b], hi_[b], hi_[a]);
      return o == Orientation::kZero ? a < b : o == Orientation::kNegative;
    }
    const bool a_later = lex_less(lo_[b], lo_[a]);
    const int later = a_later ? a : b, earlier = a_later ? b : a;
    const Orientation o = orient2d(lo_[earlier], hi_[earlier], lo_[later]);
    if (o == Orientation::kZero) {
      if (touch_a_ < 0) touch_a_ = earlier, touch_b_ = later;
      const Orientation o2 = orient2d(lo_[earlier], hi_[earlier], hi_[later]);
      if (o2 == Orientation::kZero) return a < b;
      return a_later ? o2 == Orientation::kNegative : o2 == Orientation::kPositive;
    }
    return a_later ? o == Orientation::kNegative : o == Orientation::kPositive;
  }

  // Segments a and b share a point they should not: anywhere for segments
  // of different loops or apart in one loop, beyond their common end for
  // neighbours in a loop.
  bool meet(int a, int b) const {
    const SegRef& s = segs_[a];
    const SegRef& t = segs_[b];
    const auto& loop = d_.loops[s.loop];
    const int n = static_cast<int>(loop.size());
    const auto at = [&](const SegRef& r, int k) -> const Vec2& {
      return d_.points[d_.loops[r.loop][(r.index + k) % d_.loops[r.loop].size()]];
    };
    if (s.loop == t.loop && t.index == (s.index + 1) % n) return adjacent_overlap(at(s, 0), at(s, 1), at(t, 1));
    if (s.loop == t.loop && s.index == (t.index + 1) % n) return adjacent_overlap(at(t, 0), at(t, 1), at(s, 1));
    return segments_meet(lo_[a], hi_[a], lo_[b], hi_[b]);
  }

  absl::Status report(int a, int b) const {
    const SegRef& lo = a < b ? segs_[a] : segs_[b];
    const SegRef& hi = a < b ? segs_[b] : segs_[a];
    const char* what = lo.loop == hi.loop ? " self-intersects: " : " intersects ";
    return absl::InvalidArgumentError(absl::StrCat(seg_name(lo), what, seg_name(hi)));
  }

  const PlanarDomain& d_;
  std::vector<SegRef> segs_;
  std::vector<Vec2> lo_, hi_;  // each segment's ends, lo before hi in (x, y) order
  mutable int touch_a_ = -1, touch_b_ = -1;
};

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

absl::Status validate_planar_domain(const PlanarDomain& domain, const CancelToken* cancel) {
  absl::Status st = check_indices(domain, cancel);
  if (st.ok()) st = IntersectionSweep(domain).run(cancel);
  if (st.ok()) st = check_orientation(domain);
  return st;
}

}  // namespace bicameral
