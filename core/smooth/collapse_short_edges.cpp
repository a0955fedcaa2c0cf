// File: collapse_short_edges.cpp
// See collapse_short_edges.h. Node stars are kept as triangle lists and
// updated in place; the mesh is compacted once at the end.
#include "core/smooth/collapse_short_edges.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/geom/edge_key.h"
#include "core/geom/min_angle.h"
#include "core/geom/predicates.h"
#include "core/mesh/sort_polling.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

struct Candidate {
  double ratio;
  int a, b;
};

class Collapser {
 public:
  // star: the triangles of each node
  Collapser(TriMesh2& mesh, const std::vector<bool>& fixed, std::vector<double> h, const SizeField2& size,
            double floor_deg)
      : m_(mesh), fixed_(fixed), h_(std::move(h)), size_(size), floor_(floor_deg), star_(mesh.points.size()),
        built_(mesh.points.size(), 0), moved_(mesh.points.size(), 0), dead_node_(mesh.points.size(), 0),
        dead_tri_(mesh.triangles.size(), 0) {
    // The stars as they are on entry (CSR, triangles in increasing order);
    // a node's own list is made from it the first time a collapse needs it.
    const std::size_t n = mesh.points.size();
    first_.assign(n + 1, 0);
    for (const auto& t : m_.triangles)
      for (int v : t) ++first_[v + 1];
    for (std::size_t v = 0; v < n; ++v) first_[v + 1] += first_[v];
    incident_.resize(first_[n]);
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for (std::size_t t = 0; t < m_.triangles.size(); ++t)
      for (int v : m_.triangles[t]) incident_[fill[v]++] = static_cast<int>(t);
  }

  double ratio(int a, int b) const { return (m_.points[a] - m_.points[b]).norm() / (0.5 * (h_[a] + h_[b])); }
  bool alive(int v) const { return !dead_node_[v]; }
  const std::vector<char>& dead_nodes() const { return dead_node_; }
  // Nodes a collapse moved (the kept node, its relaxed ring).
  const std::vector<char>& moved_nodes() const { return moved_; }
  const std::vector<double>& sizes() const { return h_; }
  const std::vector<char>& dead_triangles() const { return dead_tri_; }

  // Collapses a-b if every condition of the header holds.
  bool try_collapse(int a, int b) {
    if (fixed_[a] && fixed_[b]) return false;
    if (fixed_[a]) std::swap(a, b);  // a is removed, b is kept
    // The two triangles of the edge and their opposite nodes.
    std::vector<int> shared, opposite;
    for (int t : star(a)) {
      const auto& tr = m_.triangles[t];
      if (tr[0] != b && tr[1] != b && tr[2] != b) continue;
      shared.push_back(t);
      for (int v : tr)
        if (v != a && v != b) opposite.push_back(v);
    }
    if (shared.size() != 2 || opposite[0] == opposite[1]) return false;
    // Link condition: a and b have no other common neighbour.
    std::vector<int> na = neighbours(a), nb = neighbours(b), common;
    std::set_intersection(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(common));
    std::sort(opposite.begin(), opposite.end());
    if (common != opposite) return false;
    double before = 180;
    for (int v : {a, b})
      for (int t : star(v)) before = std::min(before, min_angle_of(m_.triangles[t]));
    // Where the kept node goes: onto a fixed b; else the best of the
    // midpoint, either end and the mean of both nodes' neighbours (the two
    // opposite nodes, neighbours of both, count twice: it pulls towards the
    // edge, which measured slightly better than the plain ring centroid).
    std::vector<Vec2> places;
    if (fixed_[b]) {
      places.push_back(m_.points[b]);
    } else {
      Vec2 ring = Vec2::Zero();
      int count = 0;
      for (const auto* n : {&na, &nb})
        for (int w : *n)
          if (w != a && w != b) ring += m_.points[w], ++count;
      places = {0.5 * (m_.points[a] + m_.points[b]), m_.points[a], m_.points[b], ring / std::max(count, 1)};
    }
    std::vector<int> both = star(a);
    both.insert(both.end(), star(b).begin(), star(b).end());
    const std::vector<std::array<int, 3>> kept = merged(a, b, shared, both);
    double best = -1, hp = 0;
    Vec2 p = Vec2::Zero();
    for (const Vec2& q : places) {
      const double hq = fixed_[b] ? h_[b] : size_.size_at(q);
      if (!(hq > 0) || !std::isfinite(hq)) return false;
      if (long_edge(a, b, na, nb, q, hq)) continue;
      const double angle = worst_angle(kept, [&](int w) { return w == b ? q : m_.points[w]; });
      if (angle > best) best = angle, p = q, hp = hq;
    }
    if (best < 0) {
      // Every place turns a triangle or makes a long edge: a fixed b stays
      // as it is; a free one starts the relaxation from its ring's mean.
      if (fixed_[b]) return false;
      p = places.back();
      hp = size_.size_at(p);
      if (!(hp > 0) || !std::isfinite(hp)) return false;
    }
    std::vector<std::pair<int, Vec2>> moved;
    if (best < std::min(before, floor_)) {
      // hp stays the size at the place chosen: the sweeps move p by a
      // fraction of an edge.
      if (!relaxed(a, b, shared, na, nb, p, moved)) return false;
    }
    for (const auto& [w, q] : moved) m_.points[w] = q, moved_[w] = 1;
    // Apply.
    m_.points[b] = p;
    moved_[b] = 1;
    h_[b] = hp;
    dead_node_[a] = 1;
    for (int t : shared) {
      dead_tri_[t] = 1;
      for (int v : m_.triangles[t]) erase(star(v), t);
    }
    for (int t : star(a)) {
      for (int& w : m_.triangles[t])
        if (w == a) w = b;
      star(b).push_back(t);
    }
    star(a).clear();
    return true;
  }

 private:
  // A collapse judged after a few Laplacian sweeps over the kept node (if
  // free) and the free nodes of its ring, on the merged mesh: the smallest
  // angle over every triangle these touch must stay >= min(before, floor).
  bool relaxed(int a, int b, const std::vector<int>& shared, const std::vector<int>& na, const std::vector<int>& nb,
               Vec2& p, std::vector<std::pair<int, Vec2>>& moved) const {
    std::vector<int> ring;
    std::set_union(na.begin(), na.end(), nb.begin(), nb.end(), std::back_inserter(ring));
    std::vector<int> movable;
    if (!fixed_[b]) movable.push_back(b);
    for (int w : ring)
      if (w != a && w != b && !fixed_[w]) movable.push_back(w);
    // Every triangle that a moved node or the merge touches, as it will be.
    std::vector<int> tris;
    for (int v : {a, b}) tris.insert(tris.end(), star(v).begin(), star(v).end());
    for (int w : movable) tris.insert(tris.end(), star(w).begin(), star(w).end());
    std::sort(tris.begin(), tris.end());
    tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
    double before = 180;
    for (int t : tris) before = std::min(before, min_angle_of(m_.triangles[t]));
    const double need = std::min(before, floor_);
    const std::vector<std::array<int, 3>> after = merged(a, b, shared, tris);
    std::vector<Vec2> pos;  // positions of movable nodes, in movable order
    auto where = [&](int w) -> Vec2 {
      for (std::size_t i = 0; i < movable.size(); ++i)
        if (movable[i] == w) return pos[i];
      return w == b ? p : m_.points[w];
    };
    for (int w : movable) pos.push_back(w == b ? p : m_.points[w]);
    auto worst_of = [&](int only) { return worst_angle(after, where, only); };
    for (int sweep = 0; sweep < 4; ++sweep)
      for (std::size_t i = 0; i < movable.size(); ++i) {
        const int w = movable[i];
        Vec2 c = Vec2::Zero();
        int count = 0;
        for (const auto& tr : after)
          if (tr[0] == w || tr[1] == w || tr[2] == w)
            for (int u : tr)
              if (u != w) c += where(u), ++count;
        if (count == 0) continue;
        const double old_q = worst_of(w);
        const Vec2 old = pos[i];
        pos[i] = c / count;
        if (worst_of(w) <= old_q) pos[i] = old;
      }
    if (worst_of(-1) < need) return false;
    for (std::size_t i = 0; i < movable.size(); ++i) {
      if (movable[i] == b) p = pos[i];
      else moved.emplace_back(movable[i], pos[i]);
    }
    return true;
  }

  // The triangles `tris` as they are once a is b, without the edge's two
  // (duplicates in `tris` are kept: callers pass disjoint stars or unique lists).
  std::vector<std::array<int, 3>> merged(int a, int b, const std::vector<int>& shared,
                                         const std::vector<int>& tris) const {
    std::vector<std::array<int, 3>> out;
    out.reserve(tris.size());
    for (int t : tris) {
      if (t == shared[0] || t == shared[1]) continue;
      auto tr = m_.triangles[t];
      for (int& w : tr)
        if (w == a) w = b;
      out.push_back(tr);
    }
    return out;
  }

  // The smallest angle of `tris` (only those using node `only`, if >= 0)
  // with node w at at(w); -1 if one of them is not counter-clockwise.
  template <class At>
  static double worst_angle(const std::vector<std::array<int, 3>>& tris, const At& at, int only = -1) {
    double worst = 180;
    for (const auto& tr : tris) {
      if (only >= 0 && tr[0] != only && tr[1] != only && tr[2] != only) continue;
      const Vec2 x = at(tr[0]), y = at(tr[1]), z = at(tr[2]);
      if (orient2d(x, y, z) != Orientation::kPositive) return -1;
      worst = std::min(worst, min_angle_deg(x, y, z));
    }
    return worst;
  }

  // True if the kept node at p (size hp) would be too far from a neighbour.
  bool long_edge(int a, int b, const std::vector<int>& na, const std::vector<int>& nb, const Vec2& p,
                 double hp) const {
    for (const auto* n : {&na, &nb})
      for (int w : *n)
        if (w != a && w != b && (m_.points[w] - p).norm() > kCollapseLongest * 0.5 * (h_[w] + hp)) return true;
    return false;
  }

  static void erase(std::vector<int>& v, int x) { v.erase(std::remove(v.begin(), v.end(), x), v.end()); }

  std::vector<int> neighbours(int v) const {
    std::vector<int> n;
    for (int t : star(v))
      for (int w : m_.triangles[t])
        if (w != v) n.push_back(w);
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  }

  double min_angle_of(const std::array<int, 3>& t) const {
    return min_angle_deg(m_.points[t[0]], m_.points[t[1]], m_.points[t[2]]);
  }

  TriMesh2& m_;
  const std::vector<bool>& fixed_;
  std::vector<double> h_;
  const SizeField2& size_;
  double floor_;
  // The incident triangles of each node: CSR on entry, then each node's
  // list once a collapse touched it (built_).
  std::vector<int>& star(int v) const {
    if (!built_[v]) star_[v].assign(incident_.begin() + first_[v], incident_.begin() + first_[v + 1]), built_[v] = 1;
    return star_[v];
  }

  std::vector<int> first_, incident_;
  mutable std::vector<std::vector<int>> star_;
  mutable std::vector<char> built_;
  std::vector<char> moved_;
  std::vector<char> dead_node_, dead_tri_;
};

}  // namespace

absl::StatusOr<CollapseResult> collapse_short_edges(TriMesh2& mesh, std::vector<bool>& fixed,
                                                    const SizeField2& size, double floor_deg,
                                                    std::vector<double>* sizes, const CancelToken* cancel) {
  const auto poll = [&](std::size_t i) {
    return cancel != nullptr && (i & 16383) == 16383 ? cancel->check() : absl::OkStatus();
  };
  const std::size_t n = mesh.points.size();
  if (fixed.size() != n)
    return absl::InvalidArgumentError(absl::StrCat("fixed has ", fixed.size(), " flags for ", n, " points"));
  if (sizes != nullptr && sizes->size() != n)
    return absl::InvalidArgumentError(absl::StrCat(sizes->size(), " sizes for ", n, " points"));
  std::vector<std::uint64_t> edges;
  edges.reserve(3 * mesh.triangles.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (a < b && !(fixed[a] && fixed[b])) edges.push_back(undirected_edge_key(a, b));
    }
  std::vector<double> h(n, 0);
  for (std::size_t v = 0; v < n; ++v) {
    BICAMERAL_RETURN_IF_ERROR(poll(v));
    if (sizes != nullptr && (*sizes)[v] > 0) {
      h[v] = (*sizes)[v];
      continue;
    }
    h[v] = size.size_at(mesh.points[v]);
    if (!(h[v] > 0) || !std::isfinite(h[v]))
      return absl::InvalidArgumentError(absl::StrCat("the size field returned ", h[v], " at node ", v));
  }
  Collapser c(mesh, fixed, std::move(h), size, floor_deg);
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    BICAMERAL_RETURN_IF_ERROR(poll(i));
    const std::uint64_t key = edges[i];
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    const double r = c.ratio(a, b);
    if (r < kCollapseBelow) candidates.push_back({r, a, b});
  }
  BICAMERAL_RETURN_IF_ERROR(sort_polling(
      candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) { return x.ratio < y.ratio; },
      cancel));
  CollapseResult out;
  std::vector<char> touched(n, 0);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if ((k & 1023) == 1023 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    const Candidate& e = candidates[k];
    if (!c.alive(e.a) || !c.alive(e.b) || c.ratio(e.a, e.b) >= kCollapseBelow) continue;
    if (!c.try_collapse(e.a, e.b)) continue;
    ++out.collapsed;
    touched[e.a] = touched[e.b] = 1;
  }
  if (out.collapsed == 0) {
    out.touched.assign(n, false);
    if (sizes != nullptr) *sizes = c.sizes();
    return out;
  }
  // Compact. A removed node's neighbours changed too: mark every node of a
  // triangle that now uses a collapse's kept node.
  std::vector<int> index(n, -1);
  int next = 0;
  for (std::size_t v = 0; v < n; ++v)
    if (!c.dead_nodes()[v]) index[v] = next++;
  std::vector<std::array<int, 3>> triangles;
  triangles.reserve(mesh.triangles.size());
  std::vector<bool> new_touched(next, false);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    BICAMERAL_RETURN_IF_ERROR(poll(t));
    if (c.dead_triangles()[t]) continue;
    const auto& tr = mesh.triangles[t];
    const bool changed = touched[tr[0]] || touched[tr[1]] || touched[tr[2]];
    std::array<int, 3> q{index[tr[0]], index[tr[1]], index[tr[2]]};
    if (changed)
      for (int v : q) new_touched[v] = true;
    triangles.push_back(q);
  }
  std::vector<Vec2> points;
  std::vector<bool> new_fixed;
  std::vector<double> new_sizes;
  points.reserve(next), new_fixed.reserve(next);
  for (std::size_t v = 0; v < n; ++v)
    if (index[v] >= 0) {
      points.push_back(mesh.points[v]), new_fixed.push_back(fixed[v]);
      new_sizes.push_back(c.moved_nodes()[v] ? 0.0 : c.sizes()[v]);
    }
  if (sizes != nullptr) *sizes = std::move(new_sizes);
  mesh.points = std::move(points);
  mesh.triangles = std::move(triangles);
  fixed = std::move(new_fixed);
  out.touched = std::move(new_touched);
  return out;
}

}  // namespace bicameral
