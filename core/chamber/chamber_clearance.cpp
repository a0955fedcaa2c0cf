// File: chamber_clearance.cpp
#include "core/chamber/chamber_clearance.h"

#include <algorithm>
#include <cmath>

#include "core/geom/predicates.h"

namespace bicameral {
namespace {

bool opposite(Orientation a, Orientation b) {
  return (a == Orientation::kPositive && b == Orientation::kNegative) ||
         (a == Orientation::kNegative && b == Orientation::kPositive);
}

bool in_box(const Vec2& a, const Vec2& b, const Vec2& q) {
  return std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= q.y() &&
         q.y() <= std::max(a.y(), b.y());
}

// Closed segments [p1, p2] and [q1, q2] share a point (exact).
bool segments_meet(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  const Orientation o1 = orient2d(p1, p2, q1), o2 = orient2d(p1, p2, q2);
  const Orientation o3 = orient2d(q1, q2, p1), o4 = orient2d(q1, q2, p2);
  if (opposite(o1, o2) && opposite(o3, o4)) return true;
  return (o1 == Orientation::kZero && in_box(p1, p2, q1)) || (o2 == Orientation::kZero && in_box(p1, p2, q2)) ||
         (o3 == Orientation::kZero && in_box(q1, q2, p1)) || (o4 == Orientation::kZero && in_box(q1, q2, p2));
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

// p strictly inside or on the boundary of counter-clockwise triangle t (exact).
bool in_triangle(const Vec2& p, const IdTriangle& t) {
  for (int k = 0; k < 3; ++k)
    if (orient2d(t[k].p, t[(k + 1) % 3].p, p) == Orientation::kNegative) return false;
  return true;
}

double point_triangle_distance(const Vec2& p, const IdTriangle& t) {
  if (in_triangle(p, t)) return 0;
  double d = INFINITY;
  for (int k = 0; k < 3; ++k) d = std::min(d, point_segment_distance(p, t[k].p, t[(k + 1) % 3].p));
  return d;
}

bool has_id(const IdTriangle& t, std::int64_t id) {
  return t[0].id == id || t[1].id == id || t[2].id == id;
}

}  // namespace

bool conflicts_with_segment(const IdTriangle& t, const IdPoint& a, const IdPoint& b, double clearance, bool own) {
  const bool has_a = has_id(t, a.id), has_b = has_id(t, b.id);
  if (has_a && has_b) {
    // a→b is an edge of t: t must lie on its interior (left) side.
    for (const IdPoint& v : t)
      if (v.id != a.id && v.id != b.id) return orient2d(a.p, b.p, v.p) != Orientation::kPositive;
    return true;
  }
  for (int k = 0; k < 3; ++k) {
    const IdPoint &p = t[k], &q = t[(k + 1) % 3];
    if (p.id == a.id || p.id == b.id || q.id == a.id || q.id == b.id) continue;
    if (segments_meet(p.p, q.p, a.p, b.p)) return true;
  }
  // A segment end strictly inside t (possible only when no edge crosses).
  for (const IdPoint* e : {&a, &b})
    if (!has_id(t, e->id) && in_triangle(e->p, t)) return true;
  if (own) return false;
  for (const IdPoint& v : t)
    if (v.id != a.id && v.id != b.id && point_segment_distance(v.p, a.p, b.p) < clearance) return true;
  for (const IdPoint* e : {&a, &b})
    if (!has_id(t, e->id) && point_triangle_distance(e->p, t) < clearance) return true;
  return false;
}

bool conflicts_with_triangle(const IdTriangle& t, const IdTriangle& u, double clearance) {
  int shared = 0;
  for (const IdPoint& v : t) shared += has_id(u, v.id);
  if (shared >= 2) return true;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const IdPoint &p = t[i], &q = t[(i + 1) % 3], &r = u[j], &s = u[(j + 1) % 3];
      if (p.id == r.id || p.id == s.id || q.id == r.id || q.id == s.id) continue;
      if (segments_meet(p.p, q.p, r.p, s.p)) return true;
    }
  for (const IdPoint& v : t)
    if (!has_id(u, v.id) && point_triangle_distance(v.p, u) < clearance) return true;
  for (const IdPoint& v : u)
    if (!has_id(t, v.id) && point_triangle_distance(v.p, t) < clearance) return true;
  return false;
}

bool overlaps_triangle(const IdTriangle& t, const IdTriangle& u) {
  // Separating axis with exact side tests: the interiors are disjoint iff
  // some edge of one has the whole other triangle on its outer side (or on
  // it). Shared nodes are the same point, so the test is exact for them too.
  auto separated_by_edges_of = [](const IdTriangle& a, const IdTriangle& b) {
    for (int k = 0; k < 3; ++k) {
      bool all_out = true;
      for (const IdPoint& v : b)
        if (orient2d(a[k].p, a[(k + 1) % 3].p, v.p) == Orientation::kPositive) all_out = false;
      if (all_out) return true;
    }
    return false;
  };
  return !separated_by_edges_of(t, u) && !separated_by_edges_of(u, t);
}

Box2 Box2::of(std::initializer_list<Vec2> pts) {
  Box2 b{*pts.begin(), *pts.begin()};
  for (const Vec2& p : pts) b.lo = b.lo.cwiseMin(p), b.hi = b.hi.cwiseMax(p);
  return b;
}

bool SpatialGrid::range(const Box2& box, std::int64_t r[4]) const {
  const double lim = 4e15;  // cell indices stay exact in doubles and int64
  const double v[4] = {std::floor(box.lo.x() / cell_), std::floor(box.lo.y() / cell_),
                       std::floor(box.hi.x() / cell_), std::floor(box.hi.y() / cell_)};
  for (int k = 0; k < 4; ++k) {
    if (!(std::abs(v[k]) < lim)) return false;
    r[k] = static_cast<std::int64_t>(v[k]);
  }
  return (r[2] - r[0] + 1) * (r[3] - r[1] + 1) <= kMaxCellsPerItem;
}

void SpatialGrid::insert(int id, const Box2& box) {
  std::int64_t r[4];
  if (!range(box, r)) {
    big_.push_back(id);
    return;
  }
  for (std::int64_t i = r[0]; i <= r[2]; ++i)
    for (std::int64_t j = r[1]; j <= r[3]; ++j) cells_[key(i, j)].push_back(id);
}

std::vector<int> SpatialGrid::query(const Box2& box) const {
  std::vector<int> out;
  query(box, &out);
  return out;
}

void SpatialGrid::query(const Box2& box, std::vector<int>* out) const {
  ++stamp_;
  out->clear();
  auto take = [&](int id) {
    if (id >= static_cast<int>(mark_.size())) mark_.resize(2 * id + 16, 0);
    if (mark_[id] != stamp_) mark_[id] = stamp_, out->push_back(id);
  };
  for (int id : big_) take(id);
  std::int64_t r[4];
  if (!range(box, r)) {
    for (const auto& [k, ids] : cells_)
      for (int id : ids) take(id);
    return;
  }
  for (std::int64_t i = r[0]; i <= r[2]; ++i)
    for (std::int64_t j = r[1]; j <= r[3]; ++j) {
      auto it = cells_.find(key(i, j));
      if (it != cells_.end())
        for (int id : it->second) take(id);
    }
}

}  // namespace bicameral
