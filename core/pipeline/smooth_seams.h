// File: smooth_seams.h
// After the pieces of a cut face are sewn into one mesh: the nodes along
// the cut, which each piece's mesher had to keep on it, move across it on
// the surface, and triangles along it are flipped, so that the elements
// there are like the elements elsewhere and nothing shows where the cut was.
// A node goes to the length-weighted mean of its neighbours in 3D (over the
// elements of both pieces), projected back onto the input surface; the move
// is kept only if the worst element around the node does not get worse and
// the node's elements get better as a whole. A flip is kept if the worse of
// the two triangles gets better.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/flatten/triangle_grid3.h"
#include "core/mesh/cancel.h"
#include "core/mesh/face_mesh.h"

namespace bicameral {

struct SeamSurface {
  const TriangleGrid3* grid = nullptr;  // the input triangles the mesh lies on
  const std::vector<Vec3>* normals = nullptr;  // outward unit normal of each of the grid's triangles
};

// @param[in,out] mesh  the sewn mesh (its elements counter-clockwise seen from outside)
// @param[in] movable   per node: the node may move (the cut's nodes and their
//                      neighbours, outside chambers)
// @param[in] seam      per node: the node lies on the cut (edges at it may flip)
// @return OK, or the status of `cancel` (may be null), polled every 256 nodes
//         of each sweep (the mesh is then partly smoothed: the caller drops it).
absl::Status smooth_seams(FaceMesh& mesh, const std::vector<char>& movable, const std::vector<char>& seam,
                          const SeamSurface& surface, const CancelToken* cancel = nullptr);

}  // namespace bicameral
