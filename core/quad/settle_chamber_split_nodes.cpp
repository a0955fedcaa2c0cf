// File: settle_chamber_split_nodes.cpp
#include "core/quad/settle_chamber_split_nodes.h"

#include <algorithm>

#include "absl/strings/str_cat.h"
#include "core/geom/compass_search.h"
#include "core/quad/quad_incidence.h"
#include "core/quality/quad_metrics.h"

namespace bicameral {

absl::Status settle_chamber_split_nodes(QuadMesh2& m, const std::vector<bool>& movable, int passes,
                                        const CancelToken* cancel) {
  if (passes < 0 || passes > 100)
    return absl::InvalidArgumentError(absl::StrCat("settling passes must be in [0, 100], got ", passes));
  if (movable.size() != m.points.size())
    return absl::InvalidArgumentError("settle_chamber_split_nodes: movable must have one flag per point");
  // Near-ideal (issue 21): scaled Jacobian >= 0.9 and aspect <= 1.5. A polar
  // ring cell split at its mid-radius leaves the outer half's quads longer
  // than they are thick; its split nodes move out until both halves are.
  constexpr double kGood = 0.9, kGoodAspect = 1.5, kFloor = 0.5;
  std::vector<std::vector<int>> incident(m.points.size());
  for (int q = 0; q < static_cast<int>(m.quads.size()); ++q)
    for (int v : m.quads[q])
      if (movable[v]) incident[v].push_back(q);
  struct Score {
    int good = 0;
    double worst = 1;     // of min(SJ, 0.9 x 1.5 / aspect): below 0.9 = not near-ideal
    double worst_sj = 1;  // the floor's measure
    bool operator>(const Score& o) const { return good != o.good ? good > o.good : worst > o.worst; }
  };
  auto score = [&](int i) {
    Score s;
    for (int q : incident[i]) {
      const auto& Q = m.quads[q];
      const std::array<Vec2, 4> p{m.points[Q[0]], m.points[Q[1]], m.points[Q[2]], m.points[Q[3]]};
      const double j = quad_scaled_jacobian2(p);
      const double shape = std::min(j, kGood * kGoodAspect / quad_aspect2(p));
      s.good += shape >= kGood, s.worst = std::min(s.worst, shape), s.worst_sj = std::min(s.worst_sj, j);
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
      // Only where a quad is not near-ideal: elsewhere the vertex average stands
      // (raising a good quad's worst corner would only skew its sides).
      if (best.good == static_cast<int>(incident[i].size())) continue;
      const double floor = std::min(kFloor, best.worst_sj);
      Vec2 place = start;
      const bool moved = compass_search(place, scale, 3, [&](const Vec2& p) {
        m.points[i] = p;
        const Score s = score(i);
        m.points[i] = place;
        if (s.worst_sj < floor || !(s > best)) return false;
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

}  // namespace bicameral
