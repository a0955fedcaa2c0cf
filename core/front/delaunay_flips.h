// File: delaunay_flips.h
// Lawson flips on a plain triangle mesh, for meshes put together from
// pieces (core/pipeline/mesh_pieces.h): the seams between pieces were
// boundary edges while each piece was meshed, and only once the pieces are
// one mesh can the edges across them become Delaunay.
#pragma once

#include <vector>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/mesh/tri_mesh2.h"

namespace bicameral {

// Flips every edge that is not locally Delaunay (exact incircle), except
// the edges with one triangle and those between two fixed nodes, which stay.
// Triangles keep their indices (a flip rewrites the pair in place).
// @param[in,out] mesh   triangles counter-clockwise, a manifold
// @param[in]     fixed  #points
// @return OK; the cancel token's status; Internal if the flips did not end.
absl::Status flip_to_delaunay(TriMesh2& mesh, const std::vector<bool>& fixed, const CancelToken* cancel = nullptr);

}  // namespace bicameral
