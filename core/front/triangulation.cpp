// File: triangulation.cpp
// Adjacency bookkeeping, the visibility walk, Bowyer-Watson insertion and
// edge flips of the planar triangulation (see triangulation.h).
#include "core/front/triangulation.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

inline int nxt(int i) { return i == 2 ? 0 : i + 1; }
inline int prv(int i) { return i == 0 ? 2 : i - 1; }

}  // namespace

void Triangulation::reserve(std::size_t points, std::size_t triangles) {
  points_.reserve(points);
  vtri_.reserve(points);
  vmark_.reserve(points);
  vnew_.reserve(points);
  tris_.reserve(triangles);
  cons_.reserve(triangles);
  gen_.reserve(triangles);
  tmark_.reserve(triangles);
}

int Triangulation::add_vertex(const Vec2& p) {
  points_.push_back(p);
  vtri_.push_back(-1);
  vmark_.push_back(0);
  vnew_.push_back(-1);
  return static_cast<int>(points_.size()) - 1;
}

void Triangulation::pop_vertex() {
  points_.pop_back();
  vtri_.pop_back();
  vmark_.pop_back();
  vnew_.pop_back();
}

int Triangulation::add_triangle(int a, int b, int c) {
  int t;
  if (!free_.empty()) {
    t = free_.back();
    free_.pop_back();
    ++gen_[t];
  } else {
    t = static_cast<int>(tris_.size());
    tris_.emplace_back();
    cons_.push_back(0);
    gen_.push_back(0);
    tmark_.push_back(0);
  }
  Tri& tr = tris_[t];
  tr.v = {a, b, c};
  tr.n = {-1, -1, -1};
  cons_[t] = 0;
  vtri_[a] = vtri_[b] = vtri_[c] = t;
  return t;
}

void Triangulation::kill_triangle(int t) {
  tris_[t].v = {-1, -1, -1};
  tris_[t].n = {-1, -1, -1};
  cons_[t] = 0;
  ++gen_[t];
  free_.push_back(t);
}

void Triangulation::set_constrained(int t, int i, bool on) {
  const std::uint8_t bit = static_cast<std::uint8_t>(1u << i);
  cons_[t] = on ? (cons_[t] | bit) : (cons_[t] & ~bit);
  const int u = tris_[t].n[i];
  if (u < 0) return;
  const int j = edge_to(u, t);
  const std::uint8_t ubit = static_cast<std::uint8_t>(1u << j);
  cons_[u] = on ? (cons_[u] | ubit) : (cons_[u] & ~ubit);
}

int Triangulation::edge_to(int t, int u) const {
  const Tri& tr = tris_[t];
  if (tr.n[0] == u) return 0;
  if (tr.n[1] == u) return 1;
  if (tr.n[2] == u) return 2;
  return -1;
}

int Triangulation::index_of(int t, int v) const {
  const Tri& tr = tris_[t];
  if (tr.v[0] == v) return 0;
  if (tr.v[1] == v) return 1;
  if (tr.v[2] == v) return 2;
  return -1;
}

void Triangulation::link(int t, int i, int u, int j) {
  tris_[t].n[i] = u;
  if (u >= 0) tris_[u].n[j] = t;
}

std::uint32_t Triangulation::next_epoch() {
  if (epoch_ >= 0x7FFFFFF0u) {  // wrap: clear the marks once
    std::fill(tmark_.begin(), tmark_.end(), 0u);
    std::fill(vmark_.begin(), vmark_.end(), 0u);
    epoch_ = 0;
  }
  return ++epoch_;
}

bool Triangulation::find_edge(int a, int b, int* t_out, int* i_out) const {
  const int start = vtri_[a];
  if (start < 0) return false;
  // Turn clockwise around a first, then counter-clockwise if a boundary
  // stopped us; every triangle of the star is visited at most once each way.
  for (int dir = 0; dir < 2; ++dir) {
    int t = start;
    for (int guard = 0; guard < (1 << 20) && t >= 0; ++guard) {
      const int k = index_of(t, a);
      const int k1 = nxt(k), k2 = prv(k);
      if (tris_[t].v[k1] == b) {
        *t_out = t;
        *i_out = k2;
        return true;
      }
      if (tris_[t].v[k2] == b) {
        *t_out = t;
        *i_out = k1;
        return true;
      }
      t = dir == 0 ? tris_[t].n[k2] : tris_[t].n[k1];
      if (t == start) return false;
    }
  }
  return false;
}

void Triangulation::rebuild_vertex_triangles() {
  std::fill(vtri_.begin(), vtri_.end(), -1);
  for (int t = 0; t < num_slots(); ++t) {
    if (!alive(t)) continue;
    for (int k = 0; k < 3; ++k) vtri_[tris_[t].v[k]] = t;
  }
}

Triangulation::Location Triangulation::locate(const Vec2& p, int start, int max_steps) const {
  Location loc;
  int t = start;
  if (t < 0 || !alive(t)) return loc;
  for (int step = 0; step < max_steps; ++step) {
    // A random first edge makes the walk terminate even where the
    // triangulation is not Delaunay (Devillers, Pion, Teillaud 2002).
    walk_seed_ ^= walk_seed_ << 13;
    walk_seed_ ^= walk_seed_ >> 7;
    walk_seed_ ^= walk_seed_ << 17;
    const int off = static_cast<int>(walk_seed_ % 3);
    const Tri& tr = tris_[t];
    int exit_edge = -1;
    bool moved = false;
    for (int k = 0; k < 3; ++k) {
      const int i = (off + k) % 3;
      const Vec2& a = points_[tr.v[nxt(i)]];
      const Vec2& b = points_[tr.v[prv(i)]];
      if (orient2d(a, b, p) != Orientation::kNegative) continue;
      if (tr.n[i] < 0) {
        exit_edge = i;
        continue;
      }
      t = tr.n[i];
      moved = true;
      break;
    }
    if (moved) continue;
    loc.tri = t;
    if (exit_edge >= 0) {
      loc.kind = LocateKind::kOutside;
      loc.edge = exit_edge;
    } else {
      loc.kind = LocateKind::kInside;
    }
    return loc;
  }
  return loc;  // kFailed: step bound reached
}

double Triangulation::min_angle_sine(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double la = (b - c).squaredNorm(), lb = (c - a).squaredNorm(), lc = (a - b).squaredNorm();
  const double area2 = std::fabs(signed_area2(a, b, c));
  // The smallest angle faces the shortest edge; its sine is 2A over the
  // product of the two other edges.
  double p;
  if (la <= lb && la <= lc) p = lb * lc;
  else if (lb <= lc) p = la * lc;
  else p = la * lb;
  return p > 0.0 ? area2 / std::sqrt(p) : 0.0;
}

bool Triangulation::insert_vertex(int v, int containing, double min_sin, double min_height_constrained) {
  const Vec2 p = points_[v];
  const std::uint32_t ep = next_epoch();
  const std::uint32_t in_mark = 2 * ep, out_mark = 2 * ep + 1;
  cavity_.clear();
  boundary_.clear();
  stack_.clear();
  // Grow the cavity: triangles whose circumcircle strictly contains p,
  // connected to the containing one through unconstrained edges.
  tmark_[containing] = in_mark;
  stack_.push_back(containing);
  while (!stack_.empty()) {
    const int t = stack_.back();
    stack_.pop_back();
    cavity_.push_back(t);
    const Tri& tr = tris_[t];
    for (int i = 0; i < 3; ++i) {
      const int u = tr.n[i];
      const bool cons = constrained(t, i);
      if (u >= 0 && !cons) {
        if (tmark_[u] == in_mark) continue;
        if (tmark_[u] != out_mark) {
          const Tri& tu = tris_[u];
          if (incircle(points_[tu.v[0]], points_[tu.v[1]], points_[tu.v[2]], p) == Orientation::kPositive) {
            tmark_[u] = in_mark;
            stack_.push_back(u);
            continue;
          }
          tmark_[u] = out_mark;
        }
      }
      boundary_.push_back({tr.v[nxt(i)], tr.v[prv(i)], u, u >= 0 ? edge_to(u, t) : -1, cons});
    }
  }
  // Strict star-shapedness from p: every boundary edge sees p on its left,
  // and no vertex appears twice on the boundary.
  for (const CavityEdge& e : boundary_) {
    if (orient2d(points_[e.a], points_[e.b], p) != Orientation::kPositive) return false;
    if (vmark_[e.a] == ep) return false;
    vmark_[e.a] = ep;
  }
  if (min_sin > 0.0) {
    for (const CavityEdge& e : boundary_)
      if (min_angle_sine(points_[e.a], points_[e.b], p) < min_sin) return false;
  }
  if (min_height_constrained > 0.0) {
    for (const CavityEdge& e : boundary_) {
      if (!e.cons) continue;
      const Vec2 ab = points_[e.b] - points_[e.a], ap = p - points_[e.a];
      const double len2 = ab.squaredNorm(), u = ap.dot(ab);
      // Over the segment (not beyond its ends) and flatter than asked.
      const double cross = ab.x() * ap.y() - ab.y() * ap.x();
      if (u > 0 && u < len2 && cross < min_height_constrained * len2) return false;
    }
  }
  // No vertex may be swallowed by the cavity (it would leave the mesh).
  for (int t : cavity_) {
    for (int k = 0; k < 3; ++k) {
      if (vmark_[tris_[t].v[k]] != ep) return false;
    }
  }
  for (int t : cavity_) kill_triangle(t);
  created_.clear();
  for (const CavityEdge& e : boundary_) {
    const int t = add_triangle(e.a, e.b, v);  // edge 2 = (a, b)
    link(t, 2, e.out, e.out_edge);
    if (e.cons) cons_[t] |= 4u;
    vnew_[e.a] = t;
    created_.push_back(t);
  }
  for (int t : created_) {
    const int b = tris_[t].v[1];
    const int u = vnew_[b];  // the new triangle (b, c, v)
    tris_[t].n[0] = u;       // edge 0 = (b, v)
    tris_[u].n[1] = t;       // its edge 1 = (v, b)
  }
  return true;
}

bool Triangulation::flippable(int t, int i) const {
  const int u = tris_[t].n[i];
  if (u < 0 || constrained(t, i)) return false;
  const int j = edge_to(u, t);
  const Vec2& p = points_[tris_[t].v[i]];
  const Vec2& a = points_[tris_[t].v[nxt(i)]];
  const Vec2& b = points_[tris_[t].v[prv(i)]];
  const Vec2& w = points_[tris_[u].v[j]];
  return orient2d(p, a, w) == Orientation::kPositive && orient2d(p, w, b) == Orientation::kPositive;
}

bool Triangulation::flip(int t, int i) {
  if (!flippable(t, i)) return false;
  const int u = tris_[t].n[i];
  const int j = edge_to(u, t);
  const int p = tris_[t].v[i], a = tris_[t].v[nxt(i)], b = tris_[t].v[prv(i)];
  const int w = tris_[u].v[j];
  // Outer edges with their neighbours and flags.
  const int n1 = tris_[t].n[prv(i)];  // (p, a)
  const int n2 = tris_[t].n[nxt(i)];  // (b, p)
  const int n3 = tris_[u].n[nxt(j)];  // (a, w)
  const int n4 = tris_[u].n[prv(j)];  // (w, b)
  const bool c1 = constrained(t, prv(i)), c2 = constrained(t, nxt(i));
  const bool c3 = constrained(u, nxt(j)), c4 = constrained(u, prv(j));
  const int e1 = n1 >= 0 ? edge_to(n1, t) : -1, e2 = n2 >= 0 ? edge_to(n2, t) : -1;
  const int e3 = n3 >= 0 ? edge_to(n3, u) : -1, e4 = n4 >= 0 ? edge_to(n4, u) : -1;
  // t = (p, a, w), u = (p, w, b).
  tris_[t].v = {p, a, w};
  tris_[u].v = {p, w, b};
  link(t, 0, n3, e3);
  link(t, 2, n1, e1);
  link(u, 0, n4, e4);
  link(u, 1, n2, e2);
  tris_[t].n[1] = u;
  tris_[u].n[2] = t;
  cons_[t] = static_cast<std::uint8_t>((c3 ? 1u : 0u) | (c1 ? 4u : 0u));
  cons_[u] = static_cast<std::uint8_t>((c4 ? 1u : 0u) | (c2 ? 2u : 0u));
  ++gen_[t];
  ++gen_[u];
  vtri_[p] = t;
  vtri_[a] = t;
  vtri_[w] = t;
  vtri_[b] = u;
  return true;
}

bool Triangulation::make_delaunay() { return make_delaunay(nullptr).ok(); }

absl::Status Triangulation::make_delaunay(const CancelToken* cancel) {
  std::vector<std::pair<int, int>>& stack = flip_stack_;
  stack.clear();
  for (int t = 0; t < num_slots(); ++t) {
    if ((t & 65535) == 65535 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    if (alive(t))
      for (int i = 0; i < 3; ++i) stack.emplace_back(t, i);
  }
  const std::size_t bound = 100 * stack.size() + (std::size_t{1} << 20);
  for (std::size_t it = 0; !stack.empty(); ++it) {
    if (it > bound) return absl::InternalError("Lawson flips did not converge");
    if ((it & 8191) == 8191 && cancel != nullptr) {
      absl::Status st = cancel->check();
      if (!st.ok()) return st;
    }
    const auto [t, i] = stack.back();
    stack.pop_back();
    const int u = tris_[t].n[i];
    if (u < 0 || constrained(t, i)) continue;
    const int w = tris_[u].v[edge_to(u, t)];
    const Tri& tr = tris_[t];
    if (incircle(points_[tr.v[0]], points_[tr.v[1]], points_[tr.v[2]], points_[w]) != Orientation::kPositive) continue;
    if (!flip(t, i)) continue;
    stack.emplace_back(t, 0), stack.emplace_back(t, 2), stack.emplace_back(u, 0), stack.emplace_back(u, 1);
  }
  return absl::OkStatus();
}

}  // namespace bicameral
