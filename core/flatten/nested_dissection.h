// File: nested_dissection.h
// A fill-reducing elimination order for the sparse Cholesky factorisation
// of a mesh Laplacian: geometric nested dissection (George 1973). The nodes
// are split at the median of their widest coordinate, the nodes of one half
// that touch the other half form the separator, both halves are ordered the
// same way and the separator comes last. On surface meshes the separators
// have O(sqrt n) nodes, so the factor has O(n log n) entries; Eigen's
// built-in AMD ordering leaves noticeably more fill on these meshes, and
// METIS is not among the project's libraries.
#pragma once

#include <array>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

// @param[in] points     #V node positions
// @param[in] triangles  #F node triples (the mesh's edges give the graph)
// @param[in] eliminate  #V flags: the nodes to order (the others are not
//                       unknowns and are left out)
// @return the order: order[k] is the node eliminated k-th; it lists every
//         flagged node once.
std::vector<int> nested_dissection(const std::vector<Vec3>& points, const std::vector<std::array<int, 3>>& triangles,
                                   const std::vector<bool>& eliminate);

}  // namespace bicameral
