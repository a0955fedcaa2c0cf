// File: march_sizes.h
// Gradient limiting of a size field on a background mesh (DESIGN.md §4,
// notes/algorithms.md §1.2): given upper bounds h0 at the vertices, computes
//   h(x) = min over vertices y of ( h0(y) + g · d(x, y) ),
// d the distance inside the mesh (geodesic: around holes and re-entrant
// corners, never across them). For short edges the H-shock bound beta is the
// gradient bound g = ln(beta), so the result is beta-graded.
//
// Fast marching in Dijkstra order: the vertex with the smallest h is final;
// it relaxes its neighbours along edges, and across each incident triangle
// whose other corner is final by the Hopf-Lax update (the best point on the
// opposite edge, sizes linear along it), which removes most of the edge
// graph's directional bias. O(n log n).
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/residual/background_mesh.h"

namespace bicameral {

// @param[in]     mesh      background mesh
// @param[in]     gradient  g > 0 (ln beta)
// @param[in,out] sizes     #mesh.points: in, the upper bounds h0 (> 0); out,
//                          the limited sizes (never larger than h0)
// @param[in]     cancel    optional; polled every few thousand vertices
// @param[in]     scale     optional, #mesh.points > 0: the length on the
//                          surface of a unit step in the mesh's plane at
//                          each vertex (a curved face's chart stretch); then
//                          sizes are in surface units and d is the surface
//                          distance (each edge and triangle scaled by the
//                          mean of its vertices' scales: the chart is
//                          conformal to first order). Null: plane units.
// @return OK; InvalidArgument for a wrong length, g <= 0 or h0 <= 0; the
//   cancel token's status.
absl::Status march_sizes(const BackgroundMesh& mesh, double gradient, std::vector<double>* sizes,
                         const CancelToken* cancel = nullptr, const std::vector<double>* scale = nullptr);

}  // namespace bicameral
