// File: mesh_planar_domain.cpp
// Glue of the front mesher's stages (see mesh_planar_domain.h).
#include "core/front/mesh_planar_domain.h"

#include <cmath>

#include "absl/strings/str_cat.h"
#include "core/front/constrained_delaunay.h"
#include "core/front/frontal_insertion.h"
#include "core/front/refine_shapes.h"
#include "core/front/triangulation.h"
#include "core/front/validate_planar_domain.h"
#include "core/mesh/status_macros.h"
#include "core/smooth/collapse_short_edges.h"
#include "core/smooth/flip_valence.h"
#include "core/smooth/smooth_mesh.h"

namespace bicameral {
namespace {

// Copies the live triangles out; drops the four enclosing-box vertices that
// build_constrained_delaunay put right after the domain's points. Polls the
// cancel token (may be null): a copy of millions of triangles is not instant.
absl::Status export_mesh(const Triangulation& tri, int domain_points, const CancelToken* cancel, TriMesh2* out) {
  TriMesh2& mesh = *out;
  mesh = TriMesh2();
  const int box_end = domain_points + 4;
  mesh.points.reserve(tri.num_vertices() - 4);
  for (int v = 0; v < tri.num_vertices(); ++v)
    if (v < domain_points || v >= box_end) mesh.points.push_back(tri.point(v));
  mesh.triangles.reserve(tri.num_slots());
  for (int t = 0; t < tri.num_slots(); ++t) {
    if ((t & 65535) == 65535 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    if (!tri.alive(t)) continue;
    std::array<int, 3> tr;
    for (int k = 0; k < 3; ++k) {
      const int v = tri.vertex(t, k);
      tr[k] = v < domain_points ? v : v - 4;
    }
    mesh.triangles.push_back(tr);
  }
  return absl::OkStatus();
}

// The equilateral front's accept ratio (0.75, 1.3 times an equilateral
// triangle's 1/sqrt(3)) in proportion for a right isosceles triangle
// (1/sqrt(2)); the quads hardly depend on it.
constexpr double kRightAngledAcceptRatio = 0.92;

// A valence flip may leave a pair's smallest angle at this, if it was larger.
constexpr double kValenceFlipFloorDeg = 35.0;
// A short-edge collapse may leave its star's smallest angle at this.
constexpr double kCollapseFloorDeg = 40.0;
// Passes of the compass search after smoothing (fig19's mean: 1 pass 53.97°,
// 2 passes 54.01°, 3 passes 54.02°).
constexpr int kPolishPasses = 2;

// Smoothing, then Delaunay flips: once nodes moved, the other diagonal of
// some quadrilaterals is the better one (the Delaunay one maximises the
// smaller angle); then collapses of the edges far shorter than their size
// (collapse_short_edges.h), flips towards regular valence (flip_valence.h)
// and a last smoothing of what these changed. Domain points are fixed.
absl::Status smooth_and_flip(Triangulation* tri, int np, const std::vector<double>& vsize, const SizeField2& size,
                             int passes, bool optimal_delaunay, const CancelToken* cancel, TriMesh2* mesh) {
  std::vector<bool> fixed(mesh->points.size(), false);
  for (int v = 0; v < np; ++v) fixed[v] = true;
  // The frontal stages asked the field at every node where it stands now.
  std::vector<double> sizes(mesh->points.size());
  for (std::size_t v = 0; v < sizes.size(); ++v) sizes[v] = vsize[static_cast<int>(v) < np ? v : v + 4];
  const std::vector<Vec2> before = mesh->points;
  BICAMERAL_RETURN_IF_ERROR(smooth_mesh(*mesh, fixed, size, passes, cancel, optimal_delaunay, &sizes));
  // The sizes stay known where the nodes stayed.
  for (std::size_t v = 0; v < sizes.size(); ++v)
    if (mesh->points[v] != before[v]) sizes[v] = 0;
  for (int v = np; v < static_cast<int>(mesh->points.size()); ++v) tri->mutable_point(v + 4) = mesh->points[v];
  BICAMERAL_RETURN_IF_ERROR(tri->make_delaunay(cancel));
  BICAMERAL_RETURN_IF_ERROR(export_mesh(*tri, np, cancel, mesh));
  auto collapsed = collapse_short_edges(*mesh, fixed, size, kCollapseFloorDeg, &sizes, cancel);
  if (!collapsed.ok()) return collapsed.status();
  if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  // Then flips towards regular valence, and the smoother once more on the
  // changed nodes and their neighbours (more rounds gain nothing).
  const std::vector<bool> flipped = flip_towards_regular_valence(*mesh, fixed, kValenceFlipFloorDeg, cancel);
  if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  std::vector<bool> still(mesh->points.size(), true);
  for (const auto& t : mesh->triangles)
    if (flipped[t[0]] || flipped[t[1]] || flipped[t[2]] || collapsed->touched[t[0]] || collapsed->touched[t[1]] ||
        collapsed->touched[t[2]])
      for (int v : t) still[v] = fixed[v];
  BICAMERAL_RETURN_IF_ERROR(smooth_mesh(*mesh, still, size, passes, cancel, optimal_delaunay, &sizes));
  if (!optimal_delaunay) return absl::OkStatus();
  return polish_bad_triangles(*mesh, fixed, kPolishPasses, cancel);
}

}  // namespace

absl::StatusOr<TriMesh2> mesh_planar_domain(const PlanarDomain& domain, const SizeField2& size,
                                            const FrontOptions& options, const CancelToken* cancel) {
  BICAMERAL_RETURN_IF_ERROR(validate_planar_domain(domain, cancel));
  if (options.smoothing_passes < 0 || options.smoothing_passes > 100)
    return absl::InvalidArgumentError(absl::StrCat("smoothing_passes = ", options.smoothing_passes, " (0 .. 100 allowed)"));
  const int np = static_cast<int>(domain.points.size());
  if (static_cast<std::size_t>(np) > options.max_points)
    return absl::ResourceExhaustedError(absl::StrCat("the domain has ", np, " points, more than max_points = ",
                                                     options.max_points));
  Triangulation tri;
  BICAMERAL_RETURN_IF_ERROR(build_constrained_delaunay(domain, &tri, cancel));
  if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  std::vector<double> vsize(tri.num_vertices(), 0.0);
  for (int v = 0; v < np; ++v) {
    if ((v & 8191) == 8191 && cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    vsize[v] = size.size_at(domain.points[v]);
    if (!(vsize[v] > 0.0) || !std::isfinite(vsize[v]))
      return absl::InvalidArgumentError(absl::StrCat("the size field returned ", vsize[v], " at point ", v));
  }
  FrontalOptions fopt;
  fopt.max_vertices = options.max_points + 4;  // the box corners count in tri
  std::unique_ptr<AxisField2> cross;
  if (options.right_angled()) {
    cross = options.cross_field(domain);
    fopt.cross = cross.get();
    fopt.accept_ratio = kRightAngledAcceptRatio;
  }
  BICAMERAL_RETURN_IF_ERROR(refine_frontal(&tri, &vsize, size, fopt, cancel));
  ShapeOptions sopt;
  sopt.max_vertices = fopt.max_vertices;
  // The shape clean-up inserts circumcentres: a right-angled front's squares
  // are cocircular, and a circumcentre inside a domain corner's square would
  // split the corner into two 45° quads. Its slivers pair into quads instead.
  if (!options.right_angled()) BICAMERAL_RETURN_IF_ERROR(refine_shapes(&tri, &vsize, size, sopt, cancel));
  TriMesh2 mesh;
  BICAMERAL_RETURN_IF_ERROR(export_mesh(tri, np, cancel, &mesh));
  if (options.smoothing_passes > 0 && !options.right_angled())
    BICAMERAL_RETURN_IF_ERROR(smooth_and_flip(&tri, np, vsize, size, options.smoothing_passes,
                                              options.optimal_delaunay_smoothing, cancel, &mesh));
  return mesh;
}

}  // namespace bicameral
