// File: seam_band.h
// Where the pieces of a face meet (mesh_pieces.h), the front of each piece
// ran along the chord while the lattice beyond it kept its own direction,
// and the rows in between bend. The band around the chords (their nodes and
// the free nodes a few rings from them) is meshed again by the front, from
// the rows on both sides, and smoothed across, in square cells coloured by
// the parity of row and column: the cells of one colour in parallel, colour
// after colour, so the result does not depend on the thread count.
#pragma once

#include <functional>
#include <vector>

#include "absl/status/status.h"
#include "core/chamber/residual_domains.h"
#include "core/mesh/cancel.h"
#include "core/mesh/zoned_mesh2.h"

namespace bicameral {

// Meshes residual domains over points of the mesh given and appends the
// triangles and new points to it (mesh_residual.h).
using MeshDomains = std::function<absl::Status(const std::vector<ResidualDomain>& domains, ZonedMesh2& out)>;

// @param[in,out] z          the merged face mesh; compacted once at the end
// @param[in] loop_nodes     points 0 .. loop_nodes - 1 are the face's loop
//                           nodes, which never move
// @param[in] seeds          #points: the chord nodes
// @param[in] mesh_domains   meshes a cell's region again
// @param[in] seam_passes    smoothing passes across the band (>= 1)
// @return the first failing cell's error in cell order; the cancel token's
//         status. A cell whose region pinches or whose front fails stays as it was.
absl::Status remesh_seam_band(ZonedMesh2& z, int loop_nodes, const std::vector<char>& seeds,
                              const MeshDomains& mesh_domains, int seam_passes, const CancelToken* cancel);

}  // namespace bicameral
