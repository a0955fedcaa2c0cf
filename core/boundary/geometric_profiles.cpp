// File: geometric_profiles.cpp
#include "core/boundary/geometric_profiles.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <memory>

namespace bicameral {
namespace {

// The geometric size along one edge: node arcs (as Polyline3 measures them:
// consecutive duplicates have zero length) and the sizes there.
struct EdgeSizes {
  std::vector<double> arc, size;
  double at(double s) const {
    const std::size_t j = std::upper_bound(arc.begin(), arc.end(), s) - arc.begin();
    if (j == 0) return size.front();
    if (j >= arc.size()) return size.back();
    const double span = arc[j] - arc[j - 1];
    const double u = span > 0 ? (s - arc[j - 1]) / span : 1.0;
    return (1 - u) * size[j - 1] + u * size[j];
  }
};

// The sharp corners at either end of an edge, copied (the profile outlives
// the sizes).
struct EdgeCorners {
  std::vector<SharpCorner> at_start, at_end;
  bool empty() const { return at_start.empty() && at_end.empty(); }
};

// The corners at `node` of the faces the edge bounds, from `by_node` (sorted by node).
void corners_at(const TopoEdge& edge, int node, const std::vector<SharpCorner>& by_node,
                std::vector<SharpCorner>& out) {
  auto it = std::lower_bound(by_node.begin(), by_node.end(), node,
                             [](const SharpCorner& c, int n) { return c.node < n; });
  for (; it != by_node.end() && it->node == node; ++it)
    if (std::find(edge.faces.begin(), edge.faces.end(), it->face) != edge.faces.end()) out.push_back(*it);
}

}  // namespace

void add_geometric_sizes(const Surface& surface, const Topology& topology, const GeometricSizes& geometric,
                         double cap, std::vector<EdgeSizeProfile>& profiles) {
  const std::vector<double>& node_size = geometric.node_size;
  std::vector<SharpCorner> by_node = geometric.corners;
  std::stable_sort(by_node.begin(), by_node.end(),
                   [](const SharpCorner& a, const SharpCorner& b) { return a.node < b.node; });
  for (std::size_t e = 0; e < topology.edges.size() && e < profiles.size(); ++e) {
    const TopoEdge& edge = topology.edges[e];
    EdgeCorners corners;
    corners_at(edge, edge.nodes.front(), by_node, corners.at_start);
    corners_at(edge, edge.nodes.back(), by_node, corners.at_end);
    bool finer = !corners.empty();
    for (int n : edge.nodes) finer = finer || node_size[n] < cap;
    if (!finer) continue;
    auto sizes = std::make_shared<EdgeSizes>();
    double s = 0;
    for (std::size_t k = 0; k < edge.nodes.size(); ++k) {
      if (k > 0) s += (surface.nodes[edge.nodes[k]] - surface.nodes[edge.nodes[k - 1]]).norm();
      sizes->arc.push_back(s);
      sizes->size.push_back(node_size[edge.nodes[k]]);
    }
    const double length = s;
    EdgeSizeProfile& profile = profiles[e];
    // The geometric profile is piecewise linear: its nodes are breakpoints
    // of the integration where it is finer than the cap.
    for (std::size_t k = 1; k + 1 < sizes->arc.size(); ++k)
      if (sizes->size[k] < cap) profile.kinks.push_back(sizes->arc[k]);
    std::function<double(double)> geometric_at = [sizes](double at) { return sizes->at(at); };
    if (!corners.empty()) {
      // A control finer at the tip shortens the tip's segment to its size:
      // kept at tip_size, the segment would be that many of the control's.
      for (SharpCorner& c : corners.at_start) c.tip_size = std::min(c.tip_size, profile.size(0.0));
      for (SharpCorner& c : corners.at_end) c.tip_size = std::min(c.tip_size, profile.size(length));
      for (const SharpCorner& c : corners.at_start) profile.kinks.push_back(c.tip_size);
      for (const SharpCorner& c : corners.at_end) profile.kinks.push_back(length - c.tip_size);
      // Within a tip's tip_size its own element; beyond it the finer of the
      // corner's grading and the node sizes.
      geometric_at = [sizes, corners, length](double at) {
        double h = std::numeric_limits<double>::infinity();
        bool tip = false;
        for (const SharpCorner& c : corners.at_start) h = std::min(h, c.size_at(at)), tip = tip || at < c.tip_size;
        for (const SharpCorner& c : corners.at_end)
          h = std::min(h, c.size_at(length - at)), tip = tip || length - at < c.tip_size;
        return tip ? h : std::min(h, sizes->at(at));
      };
    }
    std::sort(profile.kinks.begin(), profile.kinks.end());
    auto law = std::move(profile.size);
    profile.size = [law = std::move(law), geometric_at = std::move(geometric_at)](double at) {
      return std::min(law(at), geometric_at(at));
    };
  }
}

}  // namespace bicameral
