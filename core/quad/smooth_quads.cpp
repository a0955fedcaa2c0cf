// File: smooth_quads.cpp
#include "core/quad/smooth_quads.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "core/mesh/status_macros.h"
#include "core/quad/quad_swaps.h"

namespace bicameral {

absl::Status smooth_quads(QuadMesh2& m, const std::vector<bool>& fixed, int passes, const CancelToken* cancel) {
  if (passes < 0 || passes > 100)
    return absl::InvalidArgumentError(absl::StrCat("smoothing passes must be in [0, 100], got ", passes));
  const int n = static_cast<int>(m.points.size());
  QuadIncidence inc;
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
      BICAMERAL_RETURN_IF_ERROR(swap_crowded_corners(m, fixed, inc, 50.0, cancel));
      BICAMERAL_RETURN_IF_ERROR(swap_bad_edges(m, fixed, inc, kGoodEnough, cancel));
      link();
      std::fill(active.begin(), active.end(), 1);
    }
    if (cancel != nullptr) {
      if (absl::Status s = cancel->check(); !s.ok()) return s;
    }
    int moved = 0;
    std::vector<char> next(n, 0);
    for (int i = 0; i < n; ++i) {
      // Every 64 nodes, skipped or not: a node's compass search can cost
      // milliseconds under the fuzzers' instrumentation, and a poll after the
      // skip below never came round on a 700-node face (1 s past its deadline).
      if (cancel != nullptr && (i & 63) == 0) {
        if (absl::Status s = cancel->check(); !s.ok()) return s;
      }
      if (fixed[i] || neighbours[i].empty() || !active[i]) continue;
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
