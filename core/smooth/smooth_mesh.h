// File: smooth_mesh.h
// Size-aware Laplacian smoothing of a planar triangle mesh. Each free node
// moves towards the weighted centroid of its neighbours with weights
// 1 / h(edge): in a graded mesh the short edges on the fine side then pull as
// hard as the long ones on the coarse side, so the gradation is kept instead
// of being flattened (in 1D the fixed point is exactly edge length = h).
// A second place is tried too, halfway from there to the mean apex of the
// equilateral triangles over the star's opposite edges; of the moves that
// pass (below), the one whose star is best is kept.
// A move is kept only if no incident triangle inverts or degenerates (exact
// orient2d) and either the worst incident triangle (by its smallest angle)
// gets better, or it stays at 45 degrees or more and the star as a whole
// gets better (the sum of the sines of its smallest angles); otherwise
// shorter steps are tried, then the node stays. Stars whose angles are all
// 55 degrees or more are left alone, a sweep after the first tries only the
// nodes whose star moved since their last try, and the size field is asked
// only at the nodes a sweep reaches.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/mesh/size_field.h"
#include "core/mesh/tri_mesh2.h"

namespace bicameral {

// @param[in,out] mesh    triangles counter-clockwise; nodes are moved in place
// @param[in]     fixed   #points flags: true = never moves (boundary nodes,
//                        chamber nodes)
// @param[in]     size    target edge length field (asked once per node)
// @param[in]     passes  sweeps over the nodes, 0 .. 100 (0 = nothing)
// @param[in]     cancel  optional; polled every few thousand nodes
// @param[in]     optimal_delaunay  also try the star's optimal-Delaunay place
//                        (raises the mean angle of graded triangle meshes)
// @param[in,out] sizes   optional, #points: the size field at each node's
//                        place on entry where the caller knows it (> 0; 0 =
//                        unknown, asked when needed); on return the same
//                        with the sizes asked filled in (still the entry places)
// @return OK; InvalidArgument if fixed or sizes has the wrong length, passes
//   is out of range, a triangle index is out of range, or the size field
//   returns a non-finite or non-positive value where it is asked; the cancel
//   token's status (the mesh is then valid but partly smoothed).
absl::Status smooth_mesh(TriMesh2& mesh, const std::vector<bool>& fixed, const SizeField2& size, int passes,
                         const CancelToken* cancel = nullptr, bool optimal_delaunay = true,
                         std::vector<double>* sizes = nullptr);

// After smoothing: a compass search at the free nodes whose star holds a
// triangle under 50° (eight directions, steps shrinking from 0.3 to 0.025
// of the star's mean edge, at most 0.25 of it from where the node was).
// A move is kept if nothing inverts, no triangle leaves 50°, the worst
// stays at 45° or above (or where it was), no edge at the node grows by
// more than 3% over its longest, and either a triangle reaches 50° or the
// star's sum of sines of smallest angles grows. Where the Laplacian and
// optimal-Delaunay places balance, a bad triangle's pull is outvoted by its
// good neighbours; the search walks past that (plate cases: mean smallest
// angle +0.2-0.4°). Triangles keep their nodes.
// @return OK; InvalidArgument as smooth_mesh (no size field is asked); the
//   cancel token's status (the mesh is then valid).
absl::Status polish_bad_triangles(TriMesh2& mesh, const std::vector<bool>& fixed, int passes,
                                  const CancelToken* cancel = nullptr);

}  // namespace bicameral
