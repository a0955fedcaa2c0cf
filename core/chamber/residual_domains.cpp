// File: residual_domains.cpp
#include "core/geom/polygon_area.h"
#include "core/chamber/residual_domains.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "absl/strings/str_format.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

std::uint64_t directed(int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); }


// Winding number of loop around q, with exact side tests (q on no edge).
int winding(const std::vector<Vec2>& pts, const std::vector<int>& loop, const Vec2& q) {
  int w = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& p = pts[loop[i]];
    const Vec2& r = pts[loop[(i + 1) % loop.size()]];
    if (p.y() <= q.y() && r.y() > q.y() && orient2d(p, r, q) == Orientation::kPositive) ++w;
    if (r.y() <= q.y() && p.y() > q.y() && orient2d(p, r, q) == Orientation::kNegative) --w;
  }
  return w;
}

// Residual half-edges: start node → end node, the residual on the left.
absl::StatusOr<std::unordered_map<int, int>> residual_edges(const PlanarDomain& face, const ChamberMesh& ch) {
  std::unordered_set<std::uint64_t> chamber_edges, face_segments;
  for (const auto& t : ch.triangles)
    for (int k = 0; k < 3; ++k) chamber_edges.insert(directed(t[k], t[(k + 1) % 3]));
  std::unordered_map<int, int> next;
  auto add = [&](int a, int b) -> absl::Status {
    if (!next.emplace(a, b).second)
      return absl::InternalError(absl::StrFormat(
          "the residual boundary passes node %d twice (a pinch between chambers and the boundary)", a));
    return absl::OkStatus();
  };
  for (const auto& loop : face.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      face_segments.insert(directed(a, b));
      if (!chamber_edges.count(directed(a, b)))
        if (absl::Status st = add(a, b); !st.ok()) return st;
    }
  for (const auto& t : ch.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      if (chamber_edges.count(directed(b, a)) || face_segments.count(directed(a, b))) continue;
      if (absl::Status st = add(b, a); !st.ok()) return st;
    }
  return next;
}

}  // namespace

absl::StatusOr<std::vector<ResidualDomain>> residual_domains(const PlanarDomain& face, const ChamberMesh& ch) {
  auto next = residual_edges(face, ch);
  if (!next.ok()) return next.status();
  // Chain the half-edges into loops.
  std::vector<std::vector<int>> loops;
  std::unordered_set<int> used;
  std::vector<int> starts;
  for (const auto& [start, unused] : *next) starts.push_back(start);
  std::sort(starts.begin(), starts.end());  // reproducible loops, whatever the hash order
  for (int start : starts) {
    if (used.count(start)) continue;
    std::vector<int> loop;
    int v = start;
    for (std::size_t guard = 0; guard <= next->size(); ++guard) {
      if (!used.insert(v).second) break;
      loop.push_back(v);
      auto it = next->find(v);
      if (it == next->end()) return absl::InternalError("a residual boundary loop is open");
      v = it->second;
    }
    if (v != start) return absl::InternalError("a residual boundary loop does not close");
    loops.push_back(std::move(loop));
  }
  // The chambers and the residual must tile the face: overlapping chamber
  // triangles (a fold) would count twice.
  double face_area = 0, chamber_area = 0, residual_area = 0;
  for (const auto& loop : face.loops) face_area += loop_signed_area(ch.points, loop);
  for (const auto& t : ch.triangles) chamber_area += loop_signed_area(ch.points, {t[0], t[1], t[2]});
  for (const auto& loop : loops) residual_area += loop_signed_area(ch.points, loop);
  if (std::abs(face_area - chamber_area - residual_area) > 1e-9 * std::abs(face_area))
    return absl::InternalError(absl::StrFormat("chambers (area %.17g) and residual (%.17g) do not tile the face (%.17g)",
                                               chamber_area, residual_area, face_area));
  std::vector<int> outer, holes;
  std::vector<double> area(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    area[l] = loop_signed_area(ch.points, loops[l]);
    if (loops[l].size() < 3 || area[l] == 0) return absl::InternalError("a residual boundary loop has no area");
    (area[l] > 0 ? outer : holes).push_back(static_cast<int>(l));
  }
  // Outer loops in a stable order (the largest first) so node numbering is reproducible.
  std::sort(outer.begin(), outer.end(), [&](int a, int b) { return area[a] > area[b]; });
  std::sort(holes.begin(), holes.end(), [&](int a, int b) { return loops[a][0] < loops[b][0]; });
  std::vector<std::vector<int>> holes_of(outer.size());
  for (int h : holes) {
    int best = -1;
    for (std::size_t o = 0; o < outer.size(); ++o)
      if (winding(ch.points, loops[outer[o]], ch.points[loops[h][0]]) != 0 &&
          (best < 0 || area[outer[o]] < area[outer[best]]))
        best = static_cast<int>(o);
    if (best < 0) return absl::InternalError("a residual hole lies in no residual region");
    holes_of[best].push_back(h);
  }
  std::vector<ResidualDomain> out;
  for (std::size_t o = 0; o < outer.size(); ++o) {
    ResidualDomain rd;
    auto add_loop = [&](int l) {
      std::vector<int> local;
      for (int v : loops[l]) {
        local.push_back(static_cast<int>(rd.point_index.size()));
        rd.point_index.push_back(v);
        rd.domain.points.push_back(ch.points[v]);
      }
      rd.domain.loops.push_back(std::move(local));
    };
    add_loop(outer[o]);
    for (int h : holes_of[o]) add_loop(h);
    out.push_back(std::move(rd));
  }
  return out;
}

}  // namespace bicameral
