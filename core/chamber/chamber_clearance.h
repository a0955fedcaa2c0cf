// File: chamber_clearance.h
// Internal to core/chamber: may a chamber triangle be kept next to a
// boundary segment or another chamber's triangle? Keeping one is only safe
// when the two do not cross or overlap (exact orient2d) AND leave a gap the
// residual mesher can fill with fair triangles: every vertex of one stays at
// least `clearance` away from the other. The minimum distance between two
// disjoint convex polygons is reached at a vertex of one of them, so these
// vertex tests measure the gap exactly.
//
// Points carry ids: two points with the same id are the same node (a shared
// boundary node) and count as touching, not as a conflict.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

struct IdPoint {
  Vec2 p;
  std::int64_t id;
};

using IdTriangle = std::array<IdPoint, 3>;

// True if triangle t (counter-clockwise) cannot be kept next to the boundary
// segment a→b (the face interior on its left): t lies on the wrong side of
// it, crosses it, or comes closer than `clearance` to it. With `own` set
// (a segment of the chamber's own loop segment, which the chamber is built
// against), only crossing and the side are checked.
bool conflicts_with_segment(const IdTriangle& t, const IdPoint& a, const IdPoint& b, double clearance, bool own);

// True if triangles t and u (of different chambers) cross, overlap, share
// an edge, or come closer than `clearance` to each other.
bool conflicts_with_triangle(const IdTriangle& t, const IdTriangle& u, double clearance);

// True if the interiors of triangles t and u (counter-clockwise) overlap.
// Triangles of one chamber may share nodes and edges, never area.
bool overlaps_triangle(const IdTriangle& t, const IdTriangle& u);

// Axis-aligned box.
struct Box2 {
  Vec2 lo, hi;
  static Box2 of(std::initializer_list<Vec2> pts);
  Box2 grown(double d) const { return {lo - Vec2(d, d), hi + Vec2(d, d)}; }
  // The open boxes meet (a shared side or corner does not count).
  bool interiors_meet(const Box2& o) const {
    return lo.x() < o.hi.x() && o.lo.x() < hi.x() && lo.y() < o.hi.y() && o.lo.y() < hi.y();
  }
  // The gap between the boxes along x or y, whichever is larger (< 0 if they meet).
  double gap(const Box2& o) const {
    return std::max(std::max(o.lo.x() - hi.x(), lo.x() - o.hi.x()), std::max(o.lo.y() - hi.y(), lo.y() - o.hi.y()));
  }
};

// Buckets of item ids on a uniform grid (hashed cells), for "what is near
// this box" queries. Items covering more than kMaxCellsPerItem cells are
// kept in one list that every query visits.
class SpatialGrid {
 public:
  explicit SpatialGrid(double cell) : cell_(cell > 0 ? cell : 1.0) {}
  void insert(int id, const Box2& box);
  // Ids whose boxes may meet `box`, each once.
  std::vector<int> query(const Box2& box) const;
  // The same into *out (cleared first), which callers reuse between queries.
  void query(const Box2& box, std::vector<int>* out) const;

 private:
  static constexpr std::int64_t kMaxCellsPerItem = 4096;
  std::int64_t key(std::int64_t i, std::int64_t j) const { return i * 2654435761LL + j; }
  bool range(const Box2& box, std::int64_t r[4]) const;
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<int> big_;
  mutable std::vector<int> mark_;
  mutable int stamp_ = 0;
};

}  // namespace bicameral
