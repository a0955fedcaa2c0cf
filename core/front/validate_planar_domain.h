// File: validate_planar_domain.h
// Checks that a PlanarDomain describes a meshable region before anything is
// meshed, and says precisely what is wrong when it does not.
#pragma once

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/mesh/planar_domain.h"

namespace bicameral {

// @param[in] domain  loops of boundary nodes (see planar_domain.h)
// @return OK, or InvalidArgument naming the loop and segment index when:
//   there is no loop; a loop has fewer than 3 points; an index is out of
//   range; a coordinate is not finite or beyond 1e100 in magnitude; a point
//   is used twice (within a loop or by two loops) or two points coincide; a
//   loop intersects itself or another loop (crossing, touching or
//   overlapping); the outer loop is not counter-clockwise or a hole is not
//   clockwise (zero area included).
// Nesting (a hole outside the outer loop or inside another hole) is
// detected later, by the constrained triangulation's flood fill.
// O(n log n) in the number of segments; polls `cancel` (may be null).
absl::Status validate_planar_domain(const PlanarDomain& domain, const CancelToken* cancel = nullptr);

}  // namespace bicameral
