// File: mesh_planar_domain_quads.h
// The residual chamber's all-quad mesher for one planar domain (issue 5,
// item 3). Route, chosen for robustness (quads only, whatever the parity):
//   1. triangulate the domain with the frontal-Delaunay mesher
//      (core/front/mesh_planar_domain.h) at options.triangle_size_factor x
//      the target quad size;
//   2. pair, split and smooth (split_into_quads.h): good triangle pairs
//      become quads split into 4, the rest split into 3; domain nodes and
//      boundary midpoints fixed.
// Step 2 halves every boundary segment, so the domain's loops must be
// discretized at 2h. This standalone route puts each boundary midpoint at
// the segment's exact midpoint; the face pipeline instead gives the shared
// discretization's own odd nodes (core/pipeline/mesh_face.cpp).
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
  double pair_min_sj = 0.6;           // pair triangles into quads of at least this scaled
                                      // Jacobian before the split; > 1 = never pair
};

// @param[in] domain  loops discretized at triangle_size_factor * size
// @param[in] size    target quad edge length
// @return quads only (never a triangle); errors as mesh_planar_domain, plus
//   InvalidArgument for options out of range and Internal if a quad comes out
//   inverted (never expected: the split of a CCW triangle is CCW).
absl::StatusOr<QuadMesh2> mesh_planar_domain_quads(const PlanarDomain& domain, const SizeField2& size,
                                                   const QuadOptions& options, const CancelToken* cancel = nullptr);

}  // namespace bicameral
