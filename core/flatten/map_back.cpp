// File: map_back.cpp
#include "core/flatten/map_back.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace bicameral {

namespace {

// A node the chart places near a moved one follows it: by the sum over the
// moved nodes b within R_b of it (R_b the longest edge at b, in the plane)
// of max(0, 1 - |a - b| / R_b) times b's move, the weights normalized past
// 1. A node right beside a boundary node moves with it, so no element folds
// over the move (a quad with an interior node 0.009 from a slot's boundary
// node folded when that node moved 0.019 onto the arc), and the weights are
// continuous in the node's place, so two nodes close together move alike
// (rules over a node's elements folded quads with a collapsed edge, whose
// two ends see different neighbours).
void follow_moved_nodes(const PlanarFaceMesh& planar, const std::vector<Vec3>& moved, const std::vector<char>& exact,
                        std::vector<Vec3>& nodes) {
  const std::size_t n = planar.points.size();
  if (std::all_of(moved.begin(), moved.end(), [](const Vec3& m) { return m.isZero(); })) return;
  const int k = planar.element_type == ElementType::kQuad ? 4 : 3;
  std::vector<double> reach(n, 0.0);
  for (std::size_t e = 0; e + k <= planar.elements.size(); e += k) {
    const int* v = &planar.elements[e];
    for (int a = 0; a < k; ++a) {
      const int b = v[(a + 1) % k];
      const double len = (planar.points[v[a]] - planar.points[b]).norm();
      reach[v[a]] = std::max(reach[v[a]], len), reach[b] = std::max(reach[b], len);
    }
  }
  std::vector<int> movers;
  double cell = 0;
  for (std::size_t b = 0; b < n; ++b)
    if (exact[b] && !moved[b].isZero() && reach[b] > 0) movers.push_back(static_cast<int>(b)), cell = std::max(cell, reach[b]);
  if (movers.empty()) return;
  // Cells of the largest reach: a node's movers are in its cell's 3 x 3 block.
  const auto key = [&](const Vec2& q) {
    return std::pair<long long, long long>(static_cast<long long>(std::floor(q.x() / cell)),
                                           static_cast<long long>(std::floor(q.y() / cell)));
  };
  std::map<std::pair<long long, long long>, std::vector<int>> cells;
  for (int b : movers) cells[key(planar.points[b])].push_back(b);
  for (std::size_t a = 0; a < n; ++a) {
    if (exact[a]) continue;
    const auto [cx, cy] = key(planar.points[a]);
    Vec3 follow = Vec3::Zero();
    double total = 0;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find({cx + dx, cy + dy});
        if (it == cells.end()) continue;
        for (int b : it->second) {
          const double w = 1.0 - (planar.points[a] - planar.points[b]).norm() / reach[b];
          if (w > 0) follow += w * moved[b], total += w;
        }
      }
    nodes[a] += total > 1 ? Vec3(follow / total) : follow;
  }
}

}  // namespace

FaceMesh map_back(int face_id, PlanarFaceMesh planar, const FaceChart& chart, std::int64_t first_id,
                  bool on_surface) {
  FaceMesh out;
  out.face_id = face_id;
  out.element_type = planar.element_type;
  const std::size_t n = planar.points.size();
  out.node_ids.reserve(n);
  out.nodes.reserve(n);
  std::int64_t next_id = first_id;
  std::vector<Vec3> moved(n, Vec3::Zero());  // NodeOrigin::moved
  std::vector<char> exact(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const NodeOrigin origin = i < planar.origins.size() ? planar.origins[i] : NodeOrigin{};
    out.node_ids.push_back(origin.id >= 0 ? origin.id : next_id++);
    if (!on_surface) {
      out.nodes.push_back(origin.exact ? origin.point : chart.to_3d(planar.points[i]));
      if (origin.exact) moved[i] = origin.moved, exact[i] = 1;
    } else if (origin.exact && origin.id >= 0) {
      out.nodes.push_back(origin.point);
      moved[i] = origin.point - chart.to_surface(planar.points[i]), exact[i] = 1;
    } else {
      out.nodes.push_back(chart.to_surface(planar.points[i]));
    }
  }
  follow_moved_nodes(planar, moved, exact, out.nodes);
  out.elements = std::move(planar.elements);
  out.zones = std::move(planar.zones);
  return out;
}

}  // namespace bicameral
