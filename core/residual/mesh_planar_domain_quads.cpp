// File: mesh_planar_domain_quads.cpp
#include "core/residual/mesh_planar_domain_quads.h"

#include <algorithm>
#include <cmath>

#include "absl/status/status.h"
#include "absl/strings/str_cat.h"

namespace bicameral {

absl::StatusOr<QuadMesh2> mesh_planar_domain_quads(const PlanarDomain& domain, const SizeField2& size,
                                                   const QuadOptions& options, const CancelToken* cancel) {
  if (!(options.triangle_size_factor > 0.0) || !std::isfinite(options.triangle_size_factor)) {
    return absl::InvalidArgumentError(
        absl::StrCat("QuadOptions.triangle_size_factor must be finite and > 0, got ", options.triangle_size_factor));
  }
  if (options.smoothing_passes < 0 || options.smoothing_passes > 100) {
    return absl::InvalidArgumentError(
        absl::StrCat("QuadOptions.smoothing_passes must be in [0, 100], got ", options.smoothing_passes));
  }
  const ScaledSizeField2 tri_size(size, options.triangle_size_factor);
  FrontOptions front = options.front;
  front.optimal_delaunay_smoothing = false;  // see FrontOptions: the triangles are paired into quads
  front.right_angled = true;
  absl::StatusOr<TriMesh2> tri = mesh_planar_domain(domain, tri_size, front, cancel);
  if (!tri.ok()) return tri.status();

  if (tri->points.size() + 2 * tri->triangles.size() > static_cast<std::size_t>(options.front.max_points)) {
    return absl::ResourceExhaustedError(absl::StrCat("all-quad split needs more than max_points = ",
                                                     options.front.max_points, " nodes"));
  }
  const std::vector<int> partner =
      pair_triangles(*tri, std::vector<int>(tri->triangles.size(), 0), options.pair_min_sj);
  // No pinned nodes: the fixed midpoints below are found from the 4- and
  // 3-splits' node order.
  absl::StatusOr<QuadMesh2> split = split_into_quads(*tri, partner, {}, {}, cancel);
  if (!split.ok()) return split.status();
  QuadMesh2& out = *split;
  // Fixed: the domain's nodes (boundary and embedded) and the midpoints of
  // boundary segments (edges of one triangle only).
  std::vector<int> uses(out.points.size(), 0);
  for (const auto& Q : out.quads) ++uses[Q[1]], ++uses[Q[3]];
  std::vector<bool> fixed(out.points.size(), false);
  for (std::size_t i = 0; i < domain.points.size(); ++i) fixed[i] = true;
  for (std::size_t i = tri->points.size(); i < out.points.size(); ++i)
    if (uses[i] == 2) fixed[i] = true;  // a midpoint of one triangle's edge (interior ones are used 4 times)
  if (absl::Status s = smooth_quads(out, fixed, options.smoothing_passes, cancel); !s.ok()) return s;
  for (std::size_t q = 0; q < out.quads.size(); ++q) {
    const auto& Q = out.quads[q];
    if (!(quad_scaled_jacobian2({out.points[Q[0]], out.points[Q[1]], out.points[Q[2]], out.points[Q[3]]}) > 0.0)) {
      return absl::InternalError(absl::StrCat("all-quad split: quad ", q, " is inverted or degenerate"));
    }
  }
  return split;
}

}  // namespace bicameral
