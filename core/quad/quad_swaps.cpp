// File: quad_swaps.cpp
#include "core/quad/quad_swaps.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/mesh/status_macros.h"

namespace bicameral {

// The better of (a b x c | c d i a) and (b x c d | d i a b).
bool try_swap(QuadMesh2& m, const std::vector<bool>& fixed, QuadIncidence& inc, int q1, int q2, int i) {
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

absl::Status swap_crowded_corners(QuadMesh2& m, const std::vector<bool>& fixed, QuadIncidence& inc, double min_angle,
                                  const CancelToken* cancel) {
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
      if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      if (!try_swap(m, fixed, inc, q1, q2, i)) break;
    }
  }
  return absl::OkStatus();
}

// One try per quad at most: a try re-optimizes six nodes twice, and where
// most quads are bad (a strip one quad wide) a try per edge costs a hundred
// times the usual time.
absl::Status swap_bad_edges(QuadMesh2& m, const std::vector<bool>& fixed, QuadIncidence& inc, double threshold,
                            const CancelToken* cancel) {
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
      if (tries == 0) return absl::OkStatus();
      --tries;
      if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
      if (try_swap(m, fixed, inc, q, other, u)) break;
    }
  }
  return absl::OkStatus();
}

}  // namespace bicameral
