// File: mesh_quad_domain.cpp
#include "core/quad/mesh_quad_domain.h"

#include <algorithm>
#include <array>

#include "absl/strings/str_format.h"
#include "core/mesh/status_macros.h"
#include "core/quad/cross_field.h"
#include "core/quad/pair_triangles.h"
#include "core/quad/settle_chamber_split_nodes.h"
#include "core/quad/smooth_quads.h"
#include "core/quad/split_into_quads.h"
#include "core/quality/quad_metrics.h"

namespace bicameral {

FrontOptions right_angled_front(FrontOptions front) {
  front.optimal_delaunay_smoothing = false;
  front.cross_field = [](const PlanarDomain& domain) { return std::make_unique<CrossField2>(domain); };
  return front;
}

absl::StatusOr<QuadMesh2> mesh_quad_domain(const ZonedMesh2& tri, int boundary_points,
                                           const std::vector<SegmentMidpoint>& midpoints,
                                           const QuadDomainOptions& options, const CancelToken* cancel) {
  const int nt = static_cast<int>(tri.mesh.points.size());
  if (boundary_points < 0 || boundary_points > nt || tri.zones.size() != tri.mesh.triangles.size() ||
      tri.pair_group.size() != tri.mesh.triangles.size() || tri.source_of_point.size() > tri.mesh.points.size())
    return absl::InvalidArgumentError(absl::StrFormat(
        "mesh_quad_domain: %d boundary points, %d zones, %d pair groups, %d source flags for %d points and %d "
        "triangles",
        boundary_points, tri.zones.size(), tri.pair_group.size(), tri.source_of_point.size(), nt,
        tri.mesh.triangles.size()));
  // Triangles pair into quads within their group: the residual, or one layer
  // of one chamber (a ring of triangles becomes a ring of quads).
  const std::vector<int> partner = pair_triangles(tri.mesh, tri.pair_group, options.pair_min_sj);
  // Pinned: the boundary, the sources and every chamber node.
  std::vector<bool> pinned(nt, false);
  for (int i = 0; i < nt; ++i)
    pinned[i] = i < boundary_points ||
                (i < static_cast<int>(tri.source_of_point.size()) && tri.source_of_point[i] >= 0);
  for (std::size_t t = 0; t < tri.mesh.triangles.size(); ++t)
    if (tri.zones[t] == Zone::kChamber)
      for (int v : tri.mesh.triangles[t]) pinned[v] = true;
  BICAMERAL_ASSIGN_OR_RETURN(QuadMesh2 q, split_into_quads(tri.mesh, partner, midpoints, pinned, cancel));
  const int ng = static_cast<int>(midpoints.size());
  // Fixed: the pinned nodes, the given midpoints and every node of a chamber
  // quad (the smoother protects the chambers).
  std::vector<bool> fixed(q.points.size(), false);
  std::copy(pinned.begin(), pinned.end(), fixed.begin());
  std::fill(fixed.begin() + nt, fixed.begin() + nt + ng, true);
  // The split's own nodes inside the chambers (cell centres, midpoints
  // between two chamber cells) are settled once, then fixed with the rest.
  // Only polar-ring cells: the vertex average is right for the lattices'
  // squares and rhombi, and moving their nodes would only trade side length.
  std::vector<bool> settle(q.points.size(), false);
  std::fill(settle.begin() + nt + ng, settle.end(), true);
  for (std::size_t k = 0; k < q.quads.size(); ++k) {
    const int t = q.parent[k];
    const bool chamber = tri.zones[t] == Zone::kChamber;
    const bool polar = chamber && t < static_cast<int>(tri.settle.size()) && tri.settle[t];
    for (int v : q.quads[k]) {
      if (chamber) fixed[v] = true;
      if (!polar) settle[v] = false;
    }
  }
  BICAMERAL_RETURN_IF_ERROR(settle_chamber_split_nodes(q, settle, options.settle_passes, cancel));
  if (options.smoothing) BICAMERAL_RETURN_IF_ERROR(smooth_quads(q, fixed, options.smoothing_passes, cancel));
  const auto inverted = [&](const std::array<int, 4>& Q) {
    return !(quad_scaled_jacobian2({q.points[Q[0]], q.points[Q[1]], q.points[Q[2]], q.points[Q[3]]}) > 0.0);
  };
  if (!options.smoothing) {
    // The split can leave a quad folded at a sharp or uneven boundary
    // (the smoothing opens it). Without the final smoothing, only the free
    // nodes of folded quads move, as far as it takes to open them.
    std::vector<bool> frozen(q.points.size(), true);
    bool any = false;
    for (const auto& Q : q.quads)
      if (inverted(Q))
        for (int v : Q) frozen[v] = fixed[v], any = true;
    if (any) BICAMERAL_RETURN_IF_ERROR(smooth_quads(q, frozen, options.smoothing_passes, cancel));
  }
  for (std::size_t k = 0; k < q.quads.size(); ++k)
    if (inverted(q.quads[k])) return absl::InternalError(absl::StrFormat("all-quad split left quad %d inverted", k));
  return q;
}

}  // namespace bicameral
