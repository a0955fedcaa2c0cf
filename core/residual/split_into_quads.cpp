// File: split_into_quads.cpp
#include "core/residual/split_into_quads.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"
#include "core/geom/compass_search.h"
#include "core/geom/edge_key.h"

namespace bicameral {
namespace {

double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double quad_sj(const QuadMesh2& m, int q) {
  const auto& Q = m.quads[q];
  return quad_scaled_jacobian2({m.points[Q[0]], m.points[Q[1]], m.points[Q[2]], m.points[Q[3]]});
}

double worst_sj(const QuadMesh2& m, const std::vector<int>& incident) {
  double w = 1.0;
  for (int q : incident) w = std::min(w, quad_sj(m, q));
  return w;
}

// Moves node i to where its worst incident quad is best, searching a
// pattern of 8 directions with a shrinking step (bounded: 24 rounds).
void optimize_node(QuadMesh2& m, int i, const std::vector<int>& incident, double scale) {
  static const double kDir[8][2] = {{1, 0}, {0.7071, 0.7071}, {0, 1}, {-0.7071, 0.7071},
                                    {-1, 0}, {-0.7071, -0.7071}, {0, -1}, {0.7071, -0.7071}};
  double best = worst_sj(m, incident);
  double step = 0.2 * scale;
  for (int round = 0; round < 24 && step > 1e-3 * scale; ++round) {
    const Vec2 p = m.points[i];
    Vec2 best_point = p;
    for (const auto& d : kDir) {
      m.points[i] = p + step * Vec2(d[0], d[1]);
      const double w = worst_sj(m, incident);
      if (w > best) best = w, best_point = m.points[i];
    }
    m.points[i] = best_point;
    if (best_point == p) step *= 0.5;
  }
}

constexpr double kPi = 3.14159265358979323846;

// Interior angle of quad q at its corner k, degrees.
double corner_angle(const QuadMesh2& m, int q, int k) {
  const auto& Q = m.quads[q];
  const Vec2 p = m.points[Q[k]];
  const Vec2 e1 = m.points[Q[(k + 1) % 4]] - p, e2 = m.points[Q[(k + 3) % 4]] - p;
  return std::atan2(cross2(e1, e2), e1.dot(e2)) * 180.0 / kPi;
}

int corner_of(const std::array<int, 4>& Q, int v) {
  for (int k = 0; k < 4; ++k)
    if (Q[k] == v) return k;
  return -1;
}

struct Incidence {
  std::vector<std::vector<int>> quads;  // per node
  void remove(int v, int q) {
    auto& list = quads[v];
    list.erase(std::remove(list.begin(), list.end(), q), list.end());
  }
};

// Swaps the diagonal of the hexagon of quads q1 = (i, a, b, x) and
// q2 = (i, x, c, d), which share the edge i-x: the better of
// (a b x c | c d i a) and (b x c d | d i a b) after the hexagon's free nodes
// are re-optimized, kept only if the quads around the hexagon rank better
// than before. Returns whether it swapped.
bool try_swap(QuadMesh2& m, const std::vector<bool>& fixed, Incidence& inc, int q1, int q2, int i) {
  const auto A = m.quads[q1], B = m.quads[q2];
  const int ka = corner_of(A, i), kb = corner_of(B, i);
  const int a = A[(ka + 1) % 4], b = A[(ka + 2) % 4], x = A[(ka + 3) % 4];
  const int c = B[(kb + 2) % 4], d = B[(kb + 3) % 4];
  const std::array<int, 6> hex = {i, a, b, x, c, d};
  for (int p = 0; p < 6; ++p)
    for (int r = p + 1; r < 6; ++r)
      if (hex[p] == hex[r]) return false;  // the two quads share more than an edge
  std::vector<int> around;  // quads touching the hexagon's nodes
  for (int v : hex) around.insert(around.end(), inc.quads[v].begin(), inc.quads[v].end());
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  // Compared worst first, then the next worst, and so on: a swap that
  // opens one crowded corner while a bad quad elsewhere in the hexagon's
  // ring stays as it is still counts as better.
  auto ranked = [&] {
    std::vector<double> v;
    for (int q : around) v.push_back(std::round(quad_sj(m, q) * 1e3) / 1e3);
    std::sort(v.begin(), v.end());
    return v;
  };
  const std::vector<double> before = ranked();
  std::array<Vec2, 6> saved;
  for (int k = 0; k < 6; ++k) saved[k] = m.points[hex[k]];
  auto relink = [&](const std::array<int, 4>& n1, const std::array<int, 4>& n2) {
    for (int v : hex) inc.remove(v, q1), inc.remove(v, q2);
    m.quads[q1] = n1, m.quads[q2] = n2;
    for (int v : n1) inc.quads[v].push_back(q1);
    for (int v : n2) inc.quads[v].push_back(q2);
  };
  std::vector<double> best = before;
  int best_option = -1;
  std::array<Vec2, 6> best_points = saved;
  const std::array<std::array<std::array<int, 4>, 2>, 2> options = {{{{{a, b, x, c}, {c, d, i, a}}},
                                                                      {{{b, x, c, d}, {d, i, a, b}}}}};
  for (int o = 0; o < 2; ++o) {
    relink(options[o][0], options[o][1]);
    // The new quads usually start folded: untangle the free nodes by
    // plain averaging over their quad edges first.
    for (int round = 0; round < 6; ++round)
      for (int v : hex) {
        if (fixed[v]) continue;
        Vec2 sum = Vec2::Zero();
        int count = 0;
        for (int q : inc.quads[v]) {
          const auto& Q = m.quads[q];
          const int kk = corner_of(Q, v);
          sum += m.points[Q[(kk + 1) % 4]] + m.points[Q[(kk + 3) % 4]];
          count += 2;
        }
        m.points[v] = sum / count;
      }
    for (int round = 0; round < 3; ++round)
      for (int k = 0; k < 6; ++k)
        if (!fixed[hex[k]]) {
          double scale = 0;
          for (int q : inc.quads[hex[k]]) {
            const auto& Q = m.quads[q];
            const int kk = corner_of(Q, hex[k]);
            scale += (m.points[Q[(kk + 1) % 4]] - m.points[hex[k]]).norm();
          }
          scale /= static_cast<double>(inc.quads[hex[k]].size());
          // Max-min from wherever the averaging left it, folded or not:
          // the swap is judged (and refused if still folded) below.
          optimize_node(m, hex[k], inc.quads[hex[k]], scale);
        }
    std::vector<double> after = ranked();
    if (after.front() > 0.0 && after > best) {
      best = std::move(after), best_option = o;
      for (int k = 0; k < 6; ++k) best_points[k] = m.points[hex[k]];
    }
    relink(A, B);
    for (int k = 0; k < 6; ++k) m.points[hex[k]] = saved[k];
  }
  if (best_option < 0) return false;
  relink(options[best_option][0], options[best_option][1]);
  for (int k = 0; k < 6; ++k) m.points[hex[k]] = best_points[k];
  return true;
}

// A fixed node shared by too many quads has too small corners there, and no
// smoothing can open them: on a straight boundary k quads share 180°, at a
// 90° corner two quads get 45° each. A diagonal swap (try_swap) of two of
// its quads takes one quad away from it. Bounded: each node is visited once,
// with at most 6 swaps.
void swap_crowded_corners(QuadMesh2& m, const std::vector<bool>& fixed, Incidence& inc, double min_angle) {
  const int n = static_cast<int>(m.points.size());
  for (int i = 0; i < n; ++i) {
    // A free node with 5 or more quads averages under 72° per corner; a fixed
    // one can be crowded with 2.
    if (inc.quads[i].size() < (fixed[i] ? 2u : 5u)) continue;
    for (int attempt = 0; attempt < 6; ++attempt) {
      // Of the incident quad pairs with a corner below min_angle at i, the
      // one with the smallest summed corner angle.
      int q1 = -1, q2 = -1;
      double best_sum = 180.0;  // the merged corner must stay convex
      for (int qa : inc.quads[i]) {
        const auto& A = m.quads[qa];
        const int x = A[(corner_of(A, i) + 3) % 4];  // A = (i, a, b, x)
        for (int qb : inc.quads[i]) {
          const auto& B = m.quads[qb];
          if (qb == qa || B[(corner_of(B, i) + 1) % 4] != x) continue;  // B = (i, x, c, d)
          // x loses a quad: with fewer than 3 left it would be a flat node.
          if (fixed[x] || inc.quads[x].size() < 4 || fixed[A[(corner_of(A, i) + 2) % 4]] ||
              fixed[B[(corner_of(B, i) + 2) % 4]])
            continue;
          const double ta = corner_angle(m, qa, corner_of(A, i)), tb = corner_angle(m, qb, corner_of(B, i));
          if (std::min(ta, tb) < min_angle && ta + tb < best_sum) best_sum = ta + tb, q1 = qa, q2 = qb;
        }
      }
      if (q1 < 0) break;
      if (!try_swap(m, fixed, inc, q1, q2, i)) break;
    }
  }
}

// Any quad still below `threshold` in scaled Jacobian: a diagonal swap
// across each of its edges shared with another quad is tried (topology the
// smoother cannot reach). Chamber quads (all nodes fixed) keep theirs; a free
// node keeps at least 3 quads. Bounded: one sweep over the quads, and as
// many tries as there are quads (a try re-optimizes six nodes twice; where
// most quads are bad, as in a strip one quad wide, trying every edge of
// every quad cost 8 tries per quad and a hundred times the usual time).
void swap_bad_edges(QuadMesh2& m, const std::vector<bool>& fixed, Incidence& inc, double threshold) {
  std::size_t tries = m.quads.size();
  auto all_fixed = [&](int q) {
    for (int v : m.quads[q])
      if (!fixed[v]) return false;
    return true;
  };
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q) {
    if (quad_sj(m, q) >= threshold || all_fixed(q)) continue;
    for (int k = 0; k < 4; ++k) {
      const auto& A = m.quads[q];
      const int u = A[k], x = A[(k + 3) % 4];  // A = (u, a, b, x)
      int other = -1;
      for (int qb : inc.quads[u]) {
        const auto& B = m.quads[qb];
        if (qb != q && B[(corner_of(B, u) + 1) % 4] == x) other = qb;  // B = (u, x, c, d)
      }
      if (other < 0 || all_fixed(other)) continue;
      const auto keeps = [&](int v) { return inc.quads[v].size() >= (fixed[v] ? 2u : 4u); };
      if (!keeps(u) || !keeps(x)) continue;
      if (tries == 0) return;
      --tries;
      if (try_swap(m, fixed, inc, q, other, u)) break;
    }
  }
}
// The corner k of quad q with an interior angle above 130° between two
// pinned sides (the corner node and both its neighbours pinned), or -1. The
// 4-split would give that whole angle to one quad and the smoother could
// not open it (a 135° boundary corner, or the tip of a chamber's rim:
// scaled Jacobian 0.707). A quad pinned at every node (a chamber's) is laid
// as it must stay.
int wide_pinned_corner(const TriMesh2& tri, const std::array<int, 4>& q, const std::vector<bool>& pinned) {
  constexpr double kWideCorner = 130.0 * kPi / 180.0;
  if (pinned.empty() || (pinned[q[0]] && pinned[q[1]] && pinned[q[2]] && pinned[q[3]])) return -1;
  for (int k = 0; k < 4; ++k) {
    if (!pinned[q[k]] || !pinned[q[(k + 1) % 4]] || !pinned[q[(k + 3) % 4]]) continue;
    const Vec2 e1 = tri.points[q[(k + 1) % 4]] - tri.points[q[k]];
    const Vec2 e2 = tri.points[q[(k + 3) % 4]] - tri.points[q[k]];
    if (std::atan2(cross2(e1, e2), e1.dot(e2)) > kWideCorner) return k;
  }
  return -1;
}

// Quad q split into 7 so that its corner j gets two quads: with q = (P0 ..
// P3) from the corner, bilinear coordinates (s, t) along P0P1 and P0P3 and
// the side midpoints kept (the neighbours' splits share them), four inner
// nodes c1 (on the diagonal from P0), c2, c3 (beside it) and z (towards P2):
//   (P0, m01, c2, c1) (P0, c1, c3, m30) (c1, c2, z, c3) (m01, P1, m12, c2)
//   (c2, m12, P2, z) (z, P2, m23, c3) (c3, m23, P3, m30).
// c1 and z have three quads each; the smoother evens the shapes out.
void split_wide_corner(const TriMesh2& tri, const std::array<int, 4>& q, const std::array<int, 4>& m, int j,
                       int parent, QuadMesh2& out) {
  const int P0 = q[j], P1 = q[(j + 1) % 4], P2 = q[(j + 2) % 4], P3 = q[(j + 3) % 4];
  const int m01 = m[j], m12 = m[(j + 1) % 4], m23 = m[(j + 2) % 4], m30 = m[(j + 3) % 4];
  auto at = [&](double s, double t) {
    const int n = static_cast<int>(out.points.size());
    out.points.push_back((1 - s) * (1 - t) * tri.points[P0] + s * (1 - t) * tri.points[P1] + s * t * tri.points[P2] +
                         (1 - s) * t * tri.points[P3]);
    return n;
  };
  const int c1 = at(0.25, 0.25), c2 = at(0.55, 0.3), c3 = at(0.3, 0.55), z = at(0.65, 0.65);
  for (const std::array<int, 4>& quad : std::array<std::array<int, 4>, 7>{{{P0, m01, c2, c1},
                                                                          {P0, c1, c3, m30},
                                                                          {c1, c2, z, c3},
                                                                          {m01, P1, m12, c2},
                                                                          {c2, m12, P2, z},
                                                                          {z, P2, m23, c3},
                                                                          {c3, m23, P3, m30}}}) {
    out.quads.push_back(quad);
    out.parent.push_back(parent);
  }
}

}  // namespace

absl::Status settle_chamber_split_nodes(QuadMesh2& m, const std::vector<bool>& movable, int passes,
                                        const CancelToken* cancel) {
  if (passes < 0 || passes > 100)
    return absl::InvalidArgumentError(absl::StrCat("settling passes must be in [0, 100], got ", passes));
  if (movable.size() != m.points.size())
    return absl::InvalidArgumentError("settle_chamber_split_nodes: movable must have one flag per point");
  constexpr double kGood = 0.9, kFloor = 0.5;
  std::vector<std::vector<int>> incident(m.points.size());
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q)
    for (int v : m.quads[q])
      if (movable[v]) incident[v].push_back(q);
  struct Score {
    int good = 0;
    double worst = 1;
    bool operator>(const Score& o) const { return good != o.good ? good > o.good : worst > o.worst; }
  };
  auto score = [&](int i) {
    Score s;
    for (int q : incident[i]) {
      const double j = quad_sj(m, q);
      s.good += j >= kGood, s.worst = std::min(s.worst, j);
    }
    return s;
  };
  for (int pass = 0; pass < passes; ++pass) {
    if (cancel != nullptr) {
      if (absl::Status s = cancel->check(); !s.ok()) return s;
    }
    bool any = false;
    for (int i = 0; i < static_cast<int>(m.points.size()); ++i) {
      if (incident[i].empty()) continue;
      const Vec2 start = m.points[i];
      double scale = 0;
      int edges = 0;
      for (int q : incident[i])
        for (int v : m.quads[q])
          if (v != i) scale += (m.points[v] - start).norm(), ++edges;
      scale /= std::max(1, edges);
      Score best = score(i);
      // Only where a quad is below 0.9: elsewhere the vertex average stands
      // (raising a good quad's worst corner would only skew its sides).
      if (best.good == static_cast<int>(incident[i].size())) continue;
      const double floor = std::min(kFloor, best.worst);
      Vec2 place = start;
      const bool moved = compass_search(place, scale, 3, [&](const Vec2& p) {
        m.points[i] = p;
        const Score s = score(i);
        m.points[i] = place;
        if (s.worst < floor || !(s > best)) return false;
        best = s;
        return true;
      });
      m.points[i] = place;
      any |= moved;
    }
    if (!any) break;
  }
  return absl::OkStatus();
}

double quad_scaled_jacobian2(const std::array<Vec2, 4>& q) {
  // Each side once (the smoother's inner loop): corner k sees side k leaving
  // and side k - 1 arriving.
  std::array<Vec2, 4> e;
  std::array<double, 4> l;
  for (int k = 0; k < 4; ++k) {
    e[k] = q[(k + 1) % 4] - q[k];
    l[k] = e[k].norm();
    if (!(l[k] > 0.0)) return -1.0;
  }
  double w = 1.0;
  for (int k = 0; k < 4; ++k) {
    const Vec2& prev = e[(k + 3) % 4];
    w = std::min(w, (prev.x() * e[k].y() - prev.y() * e[k].x()) / (l[k] * l[(k + 3) % 4]));
  }
  return w;
}

namespace {

// Alternating paths from each triangle the greedy pass left alone: lone s,
// a candidate pair (s, t1) with t1 paired to p1, a pair (p1, t2) ... up to
// a lone t_k. Re-pairing along the path pairs both ends and keeps every
// other triangle paired: two leftovers fewer (each would split into 3 kites
// with short sides). Only pairs whose quad reaches min_sj are used; the
// depth is bounded (kMaxAugmentingPairs) and each triangle has at most 3
// candidates, so the search costs a constant per leftover.
constexpr int kMaxAugmentingPairs = 4;
// The least quad an augmenting path may pair: 0.5 (the greedy pass's own
// bound) paired a few more but lifted plate_hole's neighbour size ratio
// from 1.7 to 2.6; 12 pairs deep instead of 4 found almost none more.
constexpr double kAugmentingMinSj = 0.7;

struct Arc {
  int to;
  double sj;
};

bool find_augmenting(const std::vector<std::vector<Arc>>& arcs, const std::vector<int>& partner, int t, int depth,
                     double min_sj, std::vector<char>& on_path, std::vector<int>& path) {
  for (const Arc& a : arcs[t]) {
    if (a.sj < min_sj || on_path[a.to]) continue;
    if (partner[a.to] < 0) {
      path.push_back(a.to);
      return true;
    }
    if (depth == 0) continue;
    const int mate = partner[a.to];
    if (on_path[mate]) continue;
    on_path[a.to] = on_path[mate] = 1;
    path.push_back(a.to);
    path.push_back(mate);
    if (find_augmenting(arcs, partner, mate, depth - 1, min_sj, on_path, path)) return true;
    path.pop_back();
    path.pop_back();
    on_path[a.to] = on_path[mate] = 0;
  }
  return false;
}

template <typename Candidates>
void augment_pairs(const Candidates& candidates, double min_sj, std::vector<int>* partner_out) {
  std::vector<int>& partner = *partner_out;
  const int nt = static_cast<int>(partner.size());
  std::vector<std::vector<Arc>> arcs(nt);
  for (const auto& c : candidates) {
    arcs[c.t1].push_back({c.t2, c.sj});
    arcs[c.t2].push_back({c.t1, c.sj});
  }
  std::vector<char> on_path(nt, 0);
  std::vector<int> path;
  for (int s = 0; s < nt; ++s) {
    if (partner[s] >= 0 || arcs[s].empty()) continue;
    path.assign(1, s);
    on_path[s] = 1;
    if (find_augmenting(arcs, partner, s, kMaxAugmentingPairs - 1, min_sj, on_path, path))
      for (std::size_t i = 0; i + 1 < path.size(); i += 2) {
        partner[path[i]] = path[i + 1];
        partner[path[i + 1]] = path[i];
      }
    for (int t : path) on_path[t] = 0;
  }
}

}  // namespace

std::vector<int> pair_triangles(const TriMesh2& tri, const std::vector<int>& group, double min_sj) {
  const int nt = static_cast<int>(tri.triangles.size());
  std::vector<int> partner(nt, -1);
  // Each interior edge once: the two triangles and the quad they would make.
  struct Candidate {
    double sj;
    int t1, t2;
  };
  std::vector<Candidate> candidates;
  std::unordered_map<std::uint64_t, std::pair<int, int>> first_use;  // edge -> (triangle, apex corner)
  first_use.reserve(2 * nt);
  for (int t = 0; t < nt; ++t) {
    if (group[t] < 0) continue;
    for (int k = 0; k < 3; ++k) {
      const auto& T = tri.triangles[t];
      const int u = T[(k + 1) % 3], v = T[(k + 2) % 3];
      auto [it, inserted] = first_use.try_emplace(undirected_edge_key(u, v), t, k);
      if (inserted) continue;
      const int t1 = it->second.first;
      if (group[t1] != group[t]) continue;
      const auto& T1 = tri.triangles[t1];
      const int a = T1[it->second.second], b = T[k];
      // t1 = (a, u', v') and t = (b, v', u'): the quad a u' b v'.
      const int u1 = T1[(it->second.second + 1) % 3], v1 = T1[(it->second.second + 2) % 3];
      const double sj =
          quad_scaled_jacobian2({tri.points[a], tri.points[u1], tri.points[b], tri.points[v1]});
      if (sj >= min_sj) candidates.push_back({sj, t1, t});
    }
  }
  // Greedy, best quads first (deterministic: ties by triangle index), then
  // short augmenting paths from the leftovers. Any triangle still left over
  // is split into 3 quads, so no perfect matching is needed.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    return x.sj != y.sj ? x.sj > y.sj : (x.t1 != y.t1 ? x.t1 < y.t1 : x.t2 < y.t2);
  });
  for (const Candidate& c : candidates)
    if (partner[c.t1] < 0 && partner[c.t2] < 0) partner[c.t1] = c.t2, partner[c.t2] = c.t1;
  augment_pairs(candidates, std::max(min_sj, kAugmentingMinSj), &partner);
  return partner;
}

absl::StatusOr<QuadMesh2> split_into_quads(const TriMesh2& tri, const std::vector<int>& partner,
                                           const std::vector<SegmentMidpoint>& given, const std::vector<bool>& pinned,
                                           const CancelToken* cancel) {
  QuadMesh2 out;
  const std::size_t nt = tri.triangles.size();
  if (!partner.empty() && partner.size() != nt)
    return absl::InvalidArgumentError(
        absl::StrCat("split_into_quads: ", partner.size(), " partners for ", nt, " triangles"));
  if (!pinned.empty() && pinned.size() != tri.points.size())
    return absl::InvalidArgumentError(
        absl::StrCat("split_into_quads: ", pinned.size(), " pinned flags for ", tri.points.size(), " points"));
  out.points = tri.points;
  out.points.reserve(tri.points.size() + given.size() + 2 * nt);
  out.quads.reserve(3 * nt);
  out.parent.reserve(3 * nt);
  std::unordered_map<std::uint64_t, int> midpoint;
  midpoint.reserve(2 * nt + given.size());
  for (std::size_t i = 0; i < given.size(); ++i) {
    midpoint.emplace(undirected_edge_key(given[i].a, given[i].b), static_cast<int>(out.points.size()));
    out.points.push_back(given[i].point);
  }
  std::size_t given_used = 0;
  auto mid = [&](int a, int b) {
    auto [it, inserted] = midpoint.try_emplace(undirected_edge_key(a, b), static_cast<int>(out.points.size()));
    if (inserted) {
      out.points.push_back(0.5 * (tri.points[a] + tri.points[b]));  // a + b is symmetric: both sides agree
    } else if (it->second < static_cast<int>(tri.points.size() + given.size())) {
      ++given_used;
    }
    return it->second;
  };
  for (std::size_t t = 0; t < nt; ++t) {
    if (cancel != nullptr && (t & 4095) == 0) {
      if (absl::Status s = cancel->check(); !s.ok()) return s;
    }
    const int other = partner.empty() ? -1 : partner[t];
    if (other >= 0 && other < static_cast<int>(t)) continue;  // split with its partner
    const auto& T = tri.triangles[t];
    if (other < 0) {
      const auto [a, b, c] = T;
      const int mab = mid(a, b), mbc = mid(b, c), mca = mid(c, a);
      const int g = static_cast<int>(out.points.size());
      out.points.push_back((tri.points[a] + tri.points[b] + tri.points[c]) / 3.0);
      out.quads.push_back({a, mab, g, mca});
      out.quads.push_back({b, mbc, g, mab});
      out.quads.push_back({c, mca, g, mbc});
      for (int k = 0; k < 3; ++k) out.parent.push_back(static_cast<int>(t));
      continue;
    }
    // The quad (a, u, b, v) of t = (a, u, v) and its partner (b, v, u),
    // split into 4 through its side midpoints and its centre.
    const auto& O = tri.triangles[other];
    int k = 0;
    while (k < 3 && (O[0] == T[k] || O[1] == T[k] || O[2] == T[k])) ++k;
    if (k == 3) return absl::InvalidArgumentError(absl::StrCat("split_into_quads: triangles ", t, " and ", other,
                                                                " are partners but share every node"));
    const int a = T[k], u = T[(k + 1) % 3], v = T[(k + 2) % 3];
    int b = -1;
    for (int j = 0; j < 3; ++j)
      if (O[j] != u && O[j] != v) b = O[j];
    const std::array<int, 4> q = {a, u, b, v};
    const std::array<int, 4> m = {mid(a, u), mid(u, b), mid(b, v), mid(v, a)};
    if (const int j = wide_pinned_corner(tri, q, pinned); j >= 0) {
      split_wide_corner(tri, q, m, j, static_cast<int>(t), out);
      continue;
    }
    const int g = static_cast<int>(out.points.size());
    out.points.push_back(0.25 * (tri.points[a] + tri.points[u] + tri.points[b] + tri.points[v]));
    for (int j = 0; j < 4; ++j) {
      out.quads.push_back({q[j], m[j], g, m[(j + 3) % 4]});
      out.parent.push_back(static_cast<int>(t));
    }
  }
  // A boundary segment belongs to exactly one triangle, so each given
  // midpoint is looked up exactly once.
  if (given_used != given.size())
    return absl::InvalidArgumentError(absl::StrCat("split_into_quads: ", given.size() - given_used, " of ",
                                                   given.size(), " given midpoints lie on no triangle edge"));
  return out;
}

absl::Status smooth_quads(QuadMesh2& m, const std::vector<bool>& fixed, int passes, const CancelToken* cancel) {
  if (passes < 0 || passes > 100)
    return absl::InvalidArgumentError(absl::StrCat("smoothing passes must be in [0, 100], got ", passes));
  const int n = static_cast<int>(m.points.size());
  Incidence inc;
  inc.quads.resize(n);
  std::vector<std::vector<int>> neighbours(n);
  auto link = [&] {
    for (auto& v : inc.quads) v.clear();
    for (auto& v : neighbours) v.clear();
    for (int q = 0; q < static_cast<int>(m.quads.size()); ++q) {
      for (int k = 0; k < 4; ++k) {
        const int a = m.quads[q][k], b = m.quads[q][(k + 1) % 4];
        inc.quads[a].push_back(q);
        neighbours[a].push_back(b);
        neighbours[b].push_back(a);
      }
    }
    for (auto& v : neighbours) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
  };
  link();
  const auto& incident = inc.quads;
  constexpr double kGoodEnough = 0.8;
  const int swap_pass = passes / 3;
  // Active set: a node is revisited only if it or a neighbour moved in the
  // previous pass (or the topology changed).
  std::vector<char> active(n, 1);
  for (int pass = 0; pass < passes; ++pass) {
    if (pass > 0 && (pass == swap_pass || pass == 2 * swap_pass)) {
      swap_crowded_corners(m, fixed, inc, 50.0);
      swap_bad_edges(m, fixed, inc, kGoodEnough);
      link();
      std::fill(active.begin(), active.end(), 1);
    }
    if (cancel != nullptr) {
      if (absl::Status s = cancel->check(); !s.ok()) return s;
    }
    int moved = 0;
    std::vector<char> next(n, 0);
    for (int i = 0; i < n; ++i) {
      if (fixed[i] || neighbours[i].empty() || !active[i]) continue;
      if (cancel != nullptr && (i & 4095) == 0) {
        if (absl::Status s = cancel->check(); !s.ok()) return s;
      }
      const Vec2 p = m.points[i];
      Vec2 sum(0.0, 0.0);
      double wsum = 0.0;
      for (int j : neighbours[i]) {
        const double w = (m.points[j] - p).norm();
        sum += w * m.points[j];
        wsum += w;
      }
      if (!(wsum > 0.0)) continue;
      const Vec2 target = sum / wsum;
      const double before = worst_sj(m, incident[i]);
      double after = before;
      double step = 1.0;
      for (int tries = 0; tries < 3; ++tries, step *= 0.5) {
        m.points[i] = p + step * (target - p);
        after = worst_sj(m, incident[i]);
        if (after > before) break;
        m.points[i] = p;
        after = before;
      }
      if (after < kGoodEnough) optimize_node(m, i, incident[i], wsum / static_cast<double>(neighbours[i].size()));
      if (m.points[i] != p) {
        ++moved;
        next[i] = 1;
        for (int j : neighbours[i]) next[j] = 1;
      }
    }
    active.swap(next);
    if (moved == 0 && pass >= 2 * swap_pass) break;
  }
  return absl::OkStatus();
}

}  // namespace bicameral
