// File: loop_segments.cpp
#include "core/boundary/loop_segments.h"

#include <algorithm>

#include "absl/strings/str_format.h"

namespace bicameral {

absl::StatusOr<std::vector<std::vector<LoopNode>>> face_loop_nodes(const TopoFace& face,
                                                                   const BoundaryDiscretization& boundary) {
  std::vector<std::vector<LoopNode>> out;
  // Boundary ids are dense in [0, node_count) (prepare_surface checks a
  // given boundary's): a flag per id, not a hash set of millions.
  std::vector<char> seen(static_cast<std::size_t>(std::max<std::int64_t>(boundary.node_count, 0)), 0);
  for (const FaceLoop& loop : face.loops) {
    std::vector<LoopNode> nodes;
    for (const EdgeUse& use : loop.uses) {
      const EdgeDiscretization& d = boundary.edges[use.edge];
      const std::size_t n = d.node_ids.size();
      for (std::size_t j = 0; j + 1 < n; ++j) {
        const std::size_t i = use.forward ? j : n - 1 - j;
        const std::int64_t id = d.node_ids[i];
        if (id < 0 || id >= boundary.node_count)
          return absl::InternalError(absl::StrFormat("face %d: boundary node id %d is out of range [0, %d)", face.id,
                                                     id, boundary.node_count));
        if (seen[static_cast<std::size_t>(id)]++)
          return absl::FailedPreconditionError(absl::StrFormat(
              "face %d: boundary node %d is visited twice (a seam or a pinched face), which planar meshing "
              "does not support",
              face.id, d.node_ids[i]));
        nodes.push_back({d.node_ids[i], d.points[i], d.curve_points.empty() ? d.points[i] : d.curve_points[i],
                         use.edge, i});
      }
    }
    out.push_back(std::move(nodes));
  }
  return out;
}

namespace {

// Distance along the edges from a control's source to a boundary node.
double graph_distance(const VirtualGeometry& vg, int control, const BoundaryDiscretization& boundary,
                      const LoopNode& node) {
  const EdgeDiscretization& d = boundary.edges[node.edge];
  const double s = d.arc[node.index], length = d.arc.back();
  const auto& ends = vg.edge_end_distance[control][node.edge];
  double dist = std::min(ends[0] + s, ends[1] + (length - s));
  const SourcePoint& src = vg.sources[control];
  if (src.kind == SourceKind::kEdgePoint && src.edge == node.edge) dist = std::min(dist, std::abs(s - src.arc));
  return dist;
}

}  // namespace

std::vector<LoopSegment> find_loop_segments(int face_index, const std::vector<std::vector<LoopNode>>& loops,
                                            const BoundaryDiscretization& boundary, const VirtualGeometry& vg,
                                            const std::vector<LocalControl>& controls) {
  std::vector<LoopSegment> out;
  for (std::size_t c = 0; c < vg.sources.size(); ++c) {
    const SourcePoint& src = vg.sources[c];
    if (src.kind == SourceKind::kFacePoint) {
      if (src.face == face_index) {
        LoopSegment seg;
        seg.control = static_cast<int>(c);
        seg.point = src.position;
        out.push_back(seg);
      }
      continue;
    }
    // Soft points sit exactly at distance R: a relative slack keeps them in.
    const double radius = controls[c].radius * (1 + 1e-9);
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& loop = loops[l];
      const int n = static_cast<int>(loop.size());
      std::vector<bool> inside(n);
      int count = 0;
      for (int i = 0; i < n; ++i) count += inside[i] = graph_distance(vg, static_cast<int>(c), boundary, loop[i]) <= radius;
      if (count == 0) continue;
      if (count == n) {
        LoopSegment seg{static_cast<int>(c), static_cast<int>(l), {}, true, src.position};
        for (int i = 0; i < n; ++i) seg.nodes.push_back(i);
        out.push_back(std::move(seg));
        continue;
      }
      // Runs of inside nodes, starting after an outside node so none is split.
      int start = 0;
      while (inside[start]) ++start;
      for (int k = 1; k <= n; ++k) {
        const int i = (start + k) % n;
        if (!inside[i]) continue;
        LoopSegment seg{static_cast<int>(c), static_cast<int>(l), {}, false, src.position};
        while (inside[(start + k) % n] && k <= n) seg.nodes.push_back((start + k++) % n);
        out.push_back(std::move(seg));
      }
    }
  }
  return out;
}

}  // namespace bicameral
