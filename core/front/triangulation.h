// File: triangulation.h
// A triangle-based planar triangulation with adjacency: the working data
// structure of the front mesher. Triangle t stores its three vertices
// counter-clockwise and, for each i, the neighbour across edge i (the edge
// opposite vertex i: v[i+1] -> v[i+2]) or -1, plus a "constrained" flag per
// edge. Constrained edges (the boundary segments) are never crossed by a
// cavity, never flipped and never split.
//
// Points are inserted by Bowyer-Watson with the exact incircle predicate; the
// cavity grows from the triangle that contains the point across
// unconstrained edges only, so a constrained Delaunay triangulation stays
// one. Slots of deleted triangles are reused; each (re)use bumps the slot's
// generation so that callers can tell a stale index from a live one.
// Scratch buffers are members: an insertion allocates nothing once warm.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "core/geom/predicates.h"
#include "core/geom/vec.h"
#include "core/mesh/cancel.h"

namespace bicameral {

class Triangulation {
 public:
  struct Tri {
    std::array<int, 3> v{{-1, -1, -1}};
    std::array<int, 3> n{{-1, -1, -1}};
  };

  enum class LocateKind { kInside, kOutside, kFailed };
  struct Location {
    LocateKind kind = LocateKind::kFailed;
    int tri = -1;   // kInside: a triangle whose closure contains p
    int edge = -1;  // kOutside: the edge of `tri` (without neighbour) p lies beyond
  };

  // --- points -----------------------------------------------------------
  int add_vertex(const Vec2& p);  // appends a point not yet in any triangle
  void pop_vertex();              // removes the last point (must be unused)
  int num_vertices() const { return static_cast<int>(points_.size()); }
  const Vec2& point(int v) const { return points_[v]; }
  Vec2& mutable_point(int v) { return points_[v]; }
  const std::vector<Vec2>& points() const { return points_; }
  // One live triangle incident to v, or -1 (kept current by every operation).
  int vertex_triangle(int v) const { return vtri_[v]; }

  // --- triangles --------------------------------------------------------
  int add_triangle(int a, int b, int c);  // no neighbours, no constraints
  void kill_triangle(int t);               // neighbours must be unlinked by the caller
  int num_slots() const { return static_cast<int>(tris_.size()); }
  bool alive(int t) const { return tris_[t].v[0] >= 0; }
  const Tri& tri(int t) const { return tris_[t]; }
  int vertex(int t, int i) const { return tris_[t].v[i]; }
  int neighbor(int t, int i) const { return tris_[t].n[i]; }
  std::uint32_t generation(int t) const { return gen_[t]; }
  bool constrained(int t, int i) const { return (cons_[t] >> i) & 1u; }
  void set_neighbor(int t, int i, int u) { tris_[t].n[i] = u; }
  // Sets the flag on both sides of edge i of t.
  void set_constrained(int t, int i, bool on);
  // The index i with neighbor(t, i) == u, or -1.
  int edge_to(int t, int u) const;
  // Index of vertex v in t, or -1.
  int index_of(int t, int v) const;
  // A triangle and edge index holding the edge {a, b} (either direction),
  // found by turning around a; false if no such edge.
  bool find_edge(int a, int b, int* t, int* i) const;
  // Recomputes vertex_triangle for every vertex from the live triangles.
  void rebuild_vertex_triangles();

  // --- operations -------------------------------------------------------
  // Visibility walk from `start` towards p (at most max_steps triangles).
  Location locate(const Vec2& p, int start, int max_steps) const;

  // Bowyer-Watson insertion of the existing, not yet inserted vertex v whose
  // point lies in the closure of triangle `containing`. Returns false, and
  // changes nothing, when the cavity is not strictly star-shaped from the
  // point (the point lies on a constrained edge or on a vertex).
  // On success created() lists the new triangles.
  // With min_sin > 0 the insertion is also refused if a new triangle would
  // have a smallest angle whose sine is below min_sin. With
  // min_height_constrained > 0 it is refused if the point stands over a
  // constrained cavity edge (projecting inside it) lower than that share of
  // the edge's length: the sliver it would make there could never be
  // flipped away.
  bool insert_vertex(int v, int containing, double min_sin = 0.0, double min_height_constrained = 0.0);
  const std::vector<int>& created() const { return created_; }
  const std::vector<int>& cavity() const { return cavity_; }  // slots freed by the last insertion

  // Flips the unconstrained edge i of t (the quadrilateral must be strictly
  // convex); afterwards t and its old neighbour hold the new diagonal.
  // Returns false if the flip is not allowed.
  bool flip(int t, int i);
  // Whether edge i of t is a strictly convex quadrilateral's diagonal.
  bool flippable(int t, int i) const;

  // Lawson flips until every unconstrained edge is locally Delaunay (which
  // also maximises the smallest angle over the flips). Returns false if a
  // flip budget proportional to the size was exhausted.
  bool make_delaunay();
  // The same, polling `cancel` (may be null) every few thousand edges:
  // OK, the token's status, or Internal if the flip budget ran out.
  absl::Status make_delaunay(const CancelToken* cancel);

  // Sine of the smallest angle of triangle (a, b, c) (0 if degenerate).
  static double min_angle_sine(const Vec2& a, const Vec2& b, const Vec2& c);

  void reserve(std::size_t points, std::size_t triangles);

 private:
  struct CavityEdge {
    int a, b;     // directed as in the cavity triangle (cavity on the left)
    int out;      // triangle across, or -1
    int out_edge; // its edge index, or -1
    bool cons;
  };

  void link(int t, int i, int u, int j);
  std::uint32_t next_epoch();

  std::vector<Vec2> points_;
  std::vector<int> vtri_;
  std::vector<Tri> tris_;
  std::vector<std::uint8_t> cons_;
  std::vector<std::uint32_t> gen_;
  std::vector<int> free_;

  // Scratch, reused across insertions.
  std::vector<std::uint32_t> tmark_;  // per slot: epoch*2 = in cavity, epoch*2+1 = tested outside
  std::vector<std::uint32_t> vmark_;  // per vertex: epoch when seen on the cavity boundary
  std::vector<int> vnew_;             // per vertex: new triangle starting there
  std::uint32_t epoch_ = 0;
  std::vector<int> stack_;
  std::vector<int> cavity_;
  std::vector<CavityEdge> boundary_;
  std::vector<std::pair<int, int>> flip_stack_;
  std::vector<int> created_;
  mutable std::uint64_t walk_seed_ = 0x9E3779B97F4A7C15ull;
};

}  // namespace bicameral
