// File: frontal_insertion.h
// Frontal-Delaunay refinement (Rebay 1993; Gmsh's "Frontal-Delaunay"): the
// triangles of a constrained Delaunay triangulation are sorted into accepted
// ones (circumradius small for the local size) and bad ones. A bad triangle
// next to an accepted one or to the boundary is "active"; the largest active
// one gets a new point on the perpendicular bisector of its front edge, at
// the height of an equilateral triangle of the local size (but no farther
// than its circumcentre), inserted by Bowyer-Watson. The front of accepted
// triangles thus advances from the boundary layer by layer. The local size
// is the mean of the edge's end sizes and the size where the point lands,
// so that graded fields are followed rather than lagged.
#pragma once

#include <cstddef>
#include <vector>

#include "absl/status/status.h"
#include "core/front/triangulation.h"
#include "core/mesh/axis_field.h"
#include "core/mesh/cancel.h"
#include "core/mesh/size_field.h"

namespace bicameral {

struct FrontalOptions {
  // Hard bound on the number of vertices of the triangulation.
  std::size_t max_vertices = 20'000'000;
  // A triangle is accepted when circumradius / local size is below this
  // (an equilateral triangle of the local size has 1/sqrt(3) = 0.577).
  double accept_ratio = 0.75;
  // A triangle two of whose edges are boundary segments meeting at less than
  // this is accepted as it is: the tip of a sharp corner (its sides sized by
  // the boundary, its third edge shorter), where a point inside would only
  // split the corner's angle. The sharp-corner angle of the geometric sizes.
  double ear_angle_deg = 30.0;
  // Right-angled: each new point completes a right isosceles triangle in
  // this cross field (its legs the local size) instead of an equilateral
  // one, so that triangle pairs make squares (all-quad faces). Null: the
  // equilateral front.
  const AxisField2* cross = nullptr;
};

struct FrontalStats {
  std::size_t inserted = 0;   // points added
  std::size_t abandoned = 0;  // active triangles accepted without a point
};

// @param[in,out] tri          a constrained Delaunay triangulation of the
//                             domain (build_constrained_delaunay); refined in place
// @param[in,out] vertex_size  #V local size at each vertex of tri (entries of
//                             unused vertices are ignored); extended for new points
// @param[in]     size         the size field (asked once per new point)
// @param[in]     cancel       polled every few hundred steps and after big cavities; may be null
// @param[out]    stats        optional counters
// @return OK; ResourceExhausted past options.max_vertices; InvalidArgument if
//   the size field returns a non-finite or non-positive size; the cancel
//   token's status; Internal if the step bound is hit.
absl::Status refine_frontal(Triangulation* tri, std::vector<double>* vertex_size, const SizeField2& size,
                            const FrontalOptions& options, const CancelToken* cancel,
                            FrontalStats* stats = nullptr);

}  // namespace bicameral
