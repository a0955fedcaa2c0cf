// File: background_mesh.cpp
// CDT of the loops + frontal refinement (core/front), then a compact copy
// with triangle adjacency (see background_mesh.h). No smoothing and no shape
// clean-up: the background only carries sizes, and a sliver interpolates as
// well as any triangle once the sizes at its corners are right.
#include "core/residual/background_mesh.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/front/constrained_delaunay.h"
#include "core/front/frontal_insertion.h"
#include "core/front/triangulation.h"
#include "core/front/validate_planar_domain.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

// Drops the four enclosing-box vertices (right after the domain's points)
// and renumbers the live triangle slots densely.
absl::StatusOr<BackgroundMesh> compact(const Triangulation& tri, int np, const CancelToken* cancel) {
  BackgroundMesh bg;
  const int box_end = np + 4;
  const auto renum = [&](int v) { return v < np ? v : v - 4; };
  for (int v = 0; v < tri.num_vertices(); ++v)
    if (v < np || v >= box_end) bg.points.push_back(tri.point(v));
  std::vector<int> id(tri.num_slots(), -1);
  int nt = 0;
  for (int t = 0; t < tri.num_slots(); ++t)
    if (tri.alive(t)) id[t] = nt++;
  bg.triangles.resize(nt);
  bg.neighbours.resize(nt);
  for (int t = 0; t < tri.num_slots(); ++t) {
    if ((t & 65535) == 65535 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    if (!tri.alive(t)) continue;
    for (int k = 0; k < 3; ++k) {
      bg.triangles[id[t]][k] = renum(tri.vertex(t, k));
      const int u = tri.neighbor(t, k);
      bg.neighbours[id[t]][k] = u >= 0 ? id[u] : -1;
    }
  }
  return bg;
}

}  // namespace

absl::StatusOr<BackgroundMesh> build_background_mesh(const PlanarDomain& domain, const std::vector<double>& node_spacing,
                                                     const SizeField2& spacing, const CancelToken* cancel) {
  BICAMERAL_RETURN_IF_ERROR(validate_planar_domain(domain, cancel));
  const int np = static_cast<int>(domain.points.size());
  if (node_spacing.size() != domain.points.size())
    return absl::InvalidArgumentError(
        absl::StrCat("background mesh: ", node_spacing.size(), " node spacings for ", np, " points"));
  Triangulation tri;
  BICAMERAL_RETURN_IF_ERROR(build_constrained_delaunay(domain, &tri, cancel));
  std::vector<double> vsize(tri.num_vertices(), 0.0);
  for (int v = 0; v < np; ++v) {
    if (!(node_spacing[v] > 0.0) || !std::isfinite(node_spacing[v]))
      return absl::InvalidArgumentError(absl::StrCat("background mesh: spacing ", node_spacing[v], " at point ", v));
    vsize[v] = node_spacing[v];
  }
  BICAMERAL_RETURN_IF_ERROR(refine_frontal(&tri, &vsize, spacing, FrontalOptions{}, cancel));
  if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  return compact(tri, np, cancel);
}

}  // namespace bicameral
