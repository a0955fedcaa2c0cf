// File: constrained_delaunay.cpp
// CDT construction: Bowyer-Watson insertion of all nodes into an enclosing
// box, segment recovery by flipping the crossed edges (Sloan, "A fast
// algorithm for generating constrained Delaunay triangulations", 1993), a
// Lawson flip pass to restore the constrained Delaunay property, and the
// flood fill that keeps only the triangles on the left of the loops.
#include "core/front/constrained_delaunay.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <utility>

#include "absl/strings/str_cat.h"
#include "core/geom/predicates.h"
#include "core/mesh/sort_polling.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

inline int nxt(int i) { return i == 2 ? 0 : i + 1; }
inline int prv(int i) { return i == 0 ? 2 : i - 1; }

bool opposite_sides(Orientation a, Orientation b) {
  return (a == Orientation::kPositive && b == Orientation::kNegative) ||
         (a == Orientation::kNegative && b == Orientation::kPositive);
}

// q strictly between a and b on their (common) line, by coordinates.
bool between(const Vec2& a, const Vec2& b, const Vec2& q) {
  return std::min(a.x(), b.x()) <= q.x() && q.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= q.y() && q.y() <= std::max(a.y(), b.y());
}

absl::Status on_segment_error(int p, int loop, int seg) {
  return absl::InvalidArgumentError(absl::StrCat("point ", p, " lies on loop ", loop, " segment ", seg));
}

// Brute force: a live triangle whose closure contains p (fallback of the walk).
int scan_for(const Triangulation& tri, const Vec2& p) {
  for (int t = 0; t < tri.num_slots(); ++t) {
    if (!tri.alive(t)) continue;
    const Vec2& a = tri.point(tri.vertex(t, 0));
    const Vec2& b = tri.point(tri.vertex(t, 1));
    const Vec2& c = tri.point(tri.vertex(t, 2));
    if (orient2d(a, b, p) != Orientation::kNegative && orient2d(b, c, p) != Orientation::kNegative &&
        orient2d(c, a, p) != Orientation::kNegative)
      return t;
  }
  return -1;
}

// Interleaves the bits of x and y (16 each) into a Morton code.
std::uint32_t morton(std::uint32_t x, std::uint32_t y) {
  std::uint32_t code = 0;
  for (int b = 0; b < 16; ++b) code |= ((x >> b) & 1u) << (2 * b) | ((y >> b) & 1u) << (2 * b + 1);
  return code;
}

absl::StatusOr<std::vector<int>> brio_order(const std::vector<Vec2>& pts, const Vec2& lo, const Vec2& hi,
                                            const CancelToken* cancel) {
  const int n = static_cast<int>(pts.size());
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  // Deterministic shuffle (same mesh for the same input, every run).
  std::uint64_t seed = 0x2545F4914F6CDD1Dull;
  for (int i = n - 1; i > 0; --i) {
    seed ^= seed << 13, seed ^= seed >> 7, seed ^= seed << 17;
    std::swap(order[i], order[static_cast<int>(seed % static_cast<std::uint64_t>(i + 1))]);
  }
  std::vector<std::uint32_t> key(n);
  const Vec2 span = (hi - lo).cwiseMax(Vec2(1e-300, 1e-300));
  for (int i = 0; i < n; ++i) {
    const Vec2 f = (pts[i] - lo).cwiseQuotient(span);
    key[i] = morton(static_cast<std::uint32_t>(f.x() * 65535.0), static_cast<std::uint32_t>(f.y() * 65535.0));
  }
  // Rounds [n/2, n), [n/4, n/2), ... from the back; sort each by key.
  for (int end = n; end > 0;) {
    const int begin = end <= 64 ? 0 : end / 2;
    BICAMERAL_RETURN_IF_ERROR(sort_polling(order.begin() + begin, order.begin() + end,
                                           [&](int a, int b) { return key[a] < key[b]; }, cancel));
    end = begin;
  }
  return order;
}

absl::Status insert_nodes(const PlanarDomain& d, Triangulation* tri, const CancelToken* cancel) {
  // Enclosing box, twice the extent away, so no node is near its hull.
  Vec2 lo = d.points[0], hi = d.points[0];
  for (const Vec2& p : d.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double ext = std::max((hi - lo).maxCoeff(), 1e-300);
  lo.array() -= 2 * ext;
  hi.array() += 2 * ext;
  for (const Vec2& p : d.points) tri->add_vertex(p);
  const int b0 = tri->add_vertex(lo), b1 = tri->add_vertex({hi.x(), lo.y()});
  const int b2 = tri->add_vertex(hi), b3 = tri->add_vertex({lo.x(), hi.y()});
  const int t0 = tri->add_triangle(b0, b1, b2), t1 = tri->add_triangle(b0, b2, b3);
  tri->set_neighbor(t0, 1, t1);  // t0 edge 1 = (b2, b0)
  tri->set_neighbor(t1, 2, t0);  // t1 edge 2 = (b0, b2)
  // Insertion order: a biased randomized insertion order (Amenta, Choi,
  // Rote 2003): rounds of doubling size drawn at random, each round sorted
  // along a Morton curve. Loop order would be shorter to walk, but boundary
  // nodes are nearly collinear, and inserting them in order makes every
  // cavity a fan over all earlier nodes: O(n^2) (half a second for the
  // 5,000 nodes of a 100 x 100 plate at size 0.08).
  BICAMERAL_ASSIGN_OR_RETURN(const std::vector<int> order, brio_order(d.points, lo, hi, cancel));
  int hint = t0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const int v = order[k];
    if ((k & 1023) == 1023 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    Triangulation::Location loc = tri->locate(tri->point(v), hint, 4 * tri->num_slots() + 64);
    int t = loc.kind == Triangulation::LocateKind::kInside ? loc.tri : scan_for(*tri, tri->point(v));
    if (t < 0 || !tri->insert_vertex(v, t))
      return absl::InternalError(absl::StrCat("CDT: could not insert point ", v));
    hint = tri->created().front();
  }
  return absl::OkStatus();
}

using EdgeQueue = std::deque<std::pair<int, int>>;

// The edges that segment a -> b crosses, in order from a, as vertex pairs
// (right end, left end). InvalidArgument if a vertex lies on the segment.
absl::Status crossed_edges(const Triangulation& tri, int a, int b, int loop, int seg, EdgeQueue* out) {
  const Vec2& pa = tri.point(a);
  const Vec2& pb = tri.point(b);
  // 1. The triangle of a's star that the segment leaves through.
  int cur = tri.vertex_triangle(a), cross = -1;
  for (int guard = 0; guard <= tri.num_slots() && cross < 0; ++guard) {
    const int k = tri.index_of(cur, a);
    const int u = tri.vertex(cur, nxt(k)), w = tri.vertex(cur, prv(k));
    for (int q : {u, w}) {
      if (orient2d(pa, pb, tri.point(q)) == Orientation::kZero && between(pa, pb, tri.point(q)))
        return on_segment_error(q, loop, seg);
    }
    if (orient2d(pa, tri.point(u), pb) == Orientation::kPositive &&
        orient2d(pa, pb, tri.point(w)) == Orientation::kPositive) {
      cross = k;
      break;
    }
    cur = tri.neighbor(cur, nxt(k));  // next triangle counter-clockwise around a
    if (cur < 0) return absl::InternalError("CDT: open star around a loop node");
  }
  if (cross < 0) return absl::InternalError("CDT: segment start not found");
  // 2. Walk along the segment through the triangles it crosses.
  int u = tri.vertex(cur, nxt(cross)), w = tri.vertex(cur, prv(cross));  // u right of a->b, w left
  int edge = cross;
  for (int guard = 0; guard <= tri.num_slots(); ++guard) {
    out->emplace_back(u, w);
    const int nb = tri.neighbor(cur, edge);
    if (nb < 0) return absl::InternalError("CDT: segment walk left the box");
    const int z = tri.vertex(nb, tri.edge_to(nb, cur));
    if (z == b) return absl::OkStatus();
    const Orientation o = orient2d(pa, pb, tri.point(z));
    if (o == Orientation::kZero) return on_segment_error(z, loop, seg);
    // nb = (z, w, u) counter-clockwise from z; the next crossed edge is
    // (z, w) if z is right of the segment, (u, z) if left.
    if (o == Orientation::kNegative) {
      edge = tri.index_of(nb, u);  // edge opposite u = (z, w)
      u = z;
    } else {
      edge = tri.index_of(nb, w);  // edge opposite w = (u, z)
      w = z;
    }
    cur = nb;
  }
  return absl::InternalError("CDT: segment walk did not end");
}

// Makes a -> b an edge by flipping the edges it crosses (Sloan 1993): a
// crossed edge whose quadrilateral is convex is flipped; if the new diagonal
// still crosses the segment it goes back in the queue, as do edges that
// could not be flipped yet.
absl::Status recover_segment(Triangulation* tri, int a, int b, int loop, int seg) {
  int t, i;
  if (!tri->find_edge(a, b, &t, &i)) {
    EdgeQueue queue;
    BICAMERAL_RETURN_IF_ERROR(crossed_edges(*tri, a, b, loop, seg, &queue));
    const Vec2& pa = tri->point(a);
    const Vec2& pb = tri->point(b);
    const std::size_t bound = 1000 + 64 * queue.size() * queue.size();
    for (std::size_t it = 0; !queue.empty(); ++it) {
      if (it > bound) return absl::InternalError("CDT: segment recovery did not converge");
      const auto [x, y] = queue.front();
      queue.pop_front();
      if (!tri->find_edge(x, y, &t, &i)) return absl::InternalError("CDT: lost a crossed edge");
      if (!tri->flip(t, i)) {
        queue.emplace_back(x, y);  // not convex yet: retry later
        continue;
      }
      const int p = tri->vertex(t, 0), q = tri->vertex(t, 2);  // the new diagonal
      if (p == a || p == b || q == a || q == b) continue;
      const Vec2& pp = tri->point(p);
      const Vec2& pq = tri->point(q);
      if (opposite_sides(orient2d(pa, pb, pp), orient2d(pa, pb, pq)) &&
          opposite_sides(orient2d(pp, pq, pa), orient2d(pp, pq, pb)))
        queue.emplace_back(p, q);
    }
    if (!tri->find_edge(a, b, &t, &i)) return absl::InternalError("CDT: segment not recovered");
  }
  tri->set_constrained(t, i, true);
  return absl::OkStatus();
}

// Regions between constrained edges; keeps those on the left of the loops.
absl::Status remove_exterior(const PlanarDomain& d, Triangulation* tri, const CancelToken* cancel) {
  const int ns = tri->num_slots();
  std::vector<int> region(ns, -1), stack;
  int nreg = 0;
  std::size_t visited = 0;
  for (int s = 0; s < ns; ++s) {
    if (!tri->alive(s) || region[s] >= 0) continue;
    region[s] = nreg;
    stack.push_back(s);
    while (!stack.empty()) {
      if ((++visited & 65535) == 0 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        const int u = tri->neighbor(t, i);
        if (u >= 0 && !tri->constrained(t, i) && region[u] < 0) region[u] = nreg, stack.push_back(u);
      }
    }
    ++nreg;
  }
  // side: 0 unknown, 1 interior, 2 exterior; who: the loop that decided.
  std::vector<int> side(nreg, 0), who(nreg, -1);
  const int box = static_cast<int>(d.points.size());
  for (int c = 0; c < 4; ++c) side[region[tri->vertex_triangle(box + c)]] = 2;
  for (std::size_t l = 0; l < d.loops.size(); ++l) {
    const auto& loop = d.loops[l];
    for (std::size_t k = 0; k < loop.size(); ++k) {
      if ((k & 65535) == 65535 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      int t, i;
      if (!tri->find_edge(loop[k], loop[(k + 1) % loop.size()], &t, &i))
        return absl::InternalError("CDT: a segment is missing");
      // Left of a -> b is the triangle where the edge runs a -> b.
      int left = t, right = tri->neighbor(t, i);
      if (tri->vertex(t, nxt(i)) != loop[k]) std::swap(left, right);
      for (auto [t2, want] : {std::pair<int, int>{left, 1}, std::pair<int, int>{right, 2}}) {
        if (t2 < 0) continue;
        const int r = region[t2];
        if (side[r] == 0) {
          side[r] = want, who[r] = static_cast<int>(l);
        } else if (side[r] != want) {
          const std::string where = who[r] < 0 ? std::string("outside loop 0")
                                               : absl::StrCat("in conflict with loop ", who[r]);
          return absl::InvalidArgumentError(absl::StrCat("loop ", l, " segment ", k, " lies ", where,
                                                         " (a hole outside the outer loop or inside another hole)"));
        }
      }
    }
  }
  for (int t = 0; t < ns; ++t) {
    if (!tri->alive(t) || side[region[t]] == 1) continue;
    for (int i = 0; i < 3; ++i) {
      const int u = tri->neighbor(t, i);
      if (u >= 0 && side[region[u]] == 1) tri->set_neighbor(u, tri->edge_to(u, t), -1);
    }
  }
  for (int t = 0; t < ns; ++t)
    if (tri->alive(t) && side[region[t]] != 1) tri->kill_triangle(t);
  tri->rebuild_vertex_triangles();
  for (int p = 0; p < box; ++p) {
    if (tri->vertex_triangle(p) < 0)
      return absl::InvalidArgumentError(absl::StrCat("interior point ", p, " lies outside the domain"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status build_constrained_delaunay(const PlanarDomain& domain, Triangulation* tri, const CancelToken* cancel) {
  *tri = Triangulation();
  tri->reserve(domain.points.size() + 4, 2 * domain.points.size() + 8);
  absl::Status st = insert_nodes(domain, tri, cancel);
  for (std::size_t l = 0; st.ok() && l < domain.loops.size(); ++l) {
    if (cancel != nullptr) st = cancel->check();
    const auto& loop = domain.loops[l];
    for (std::size_t k = 0; st.ok() && k < loop.size(); ++k) {
      if ((k & 4095) == 4095 && cancel != nullptr) st = cancel->check();
      if (st.ok())
        st = recover_segment(tri, loop[k], loop[(k + 1) % loop.size()], static_cast<int>(l), static_cast<int>(k));
    }
  }
  if (st.ok()) st = tri->make_delaunay(cancel);
  if (st.ok()) st = remove_exterior(domain, tri, cancel);
  return st;
}

}  // namespace bicameral
