// File: mesh_planar_domain_quads.h
// The residual chamber's all-quad mesher (issue 5, item 3). Route, chosen for
// robustness (every input gives quads only, whatever the parity):
//   1. triangulate the domain with the frontal-Delaunay mesher
//      (core/front/mesh_planar_domain.h) at options.triangle_size_factor x
//      the target quad size (default 2: a quad edge is about half a
//      triangle edge);
//   2. split EVERY triangle into 3 quads through its edge midpoints and its
//      centroid (a triangle with angles >= a gives quads with angles >= a;
//      an equilateral triangle gives 60/90/120/90 kites, scaled Jacobian
//      sin 60 = 0.866);
//   3. length-weighted quad smoothing (boundary and domain nodes fixed; a
//      move is kept only if the worst incident quad's scaled Jacobian
//      improves; bounded passes).
// Consequence for the caller: step 2 halves every boundary segment. The
// domain's loops must therefore be discretized at 2h (discretize_boundary
// with the size law doubled); the midpoint put on a shared segment is its
// exact midpoint, so two neighbouring faces that split the same 2h segment
// agree node for node. No parity condition on the loops is needed.
#pragma once

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "core/front/mesh_planar_domain.h"
#include "core/front/planar_domain.h"
#include "core/front/size_field.h"
#include "core/mesh/cancel.h"
#include "core/residual/split_into_quads.h"

namespace bicameral {

struct QuadOptions {
  FrontOptions front;                 // for the triangulation (its own smoothing included)
  double triangle_size_factor = 2.0;  // triangle size = factor * size(p); must equal the
                                      // boundary spacing / quad size ratio
  int smoothing_passes = 8;           // quad smoothing sweeps, 0 .. 100
};

// @param[in] domain  loops discretized at triangle_size_factor * size
// @param[in] size    target quad edge length
// @return quads only (never a triangle); errors as mesh_planar_domain, plus
//   InvalidArgument for options out of range and Internal if a quad comes out
//   inverted (never expected: the split of a CCW triangle is CCW).
absl::StatusOr<QuadMesh2> mesh_planar_domain_quads(const PlanarDomain& domain, const SizeField2& size,
                                                   const QuadOptions& options, const CancelToken* cancel = nullptr);

}  // namespace bicameral
