// File: mesh_pieces.h
// A face cut into pieces (face_pieces.h) meshed piece by piece, in parallel
// (parallel_within.h), and put back together: the face's loop nodes first,
// then the chord nodes, then each piece's own nodes in piece order, so the
// merged mesh is the same whatever the thread count. The chord nodes were
// fixed while each piece was meshed; in the merged mesh the band around
// each chord (its nodes and the free nodes a few rings from them) is meshed
// again by the front, from the rows on both sides, and smoothed across
// (seam_band.h), so the seams leave no line of bent rows.
#pragma once

#include <functional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/residual_domains.h"
#include "core/mesh/cancel.h"
#include "core/mesh/zoned_mesh2.h"
#include "core/pipeline/face_pieces.h"
#include "core/pipeline/seam_band.h"

namespace bicameral {

// Meshes one piece (or a whole face): its zoned mesh over its own points
// first (loop nodes, embedded points), then its new nodes.
using MeshPart =
    std::function<absl::StatusOr<ZonedMesh2>(const FaceLoops& loops, const std::vector<LocalChamber>& chambers)>;

// @param[in] loops        the face's loops (its loop nodes are merged points 0 ..)
// @param[in] pieces       split_face() of the face, at least two pieces
// @param[in] mesh_domains meshes the seams' region again
// @param[in] seam_passes  smoothing passes across the seams (0 = none)
// @return the face's zoned mesh; the first failing piece's error (in piece order).
absl::StatusOr<ZonedMesh2> mesh_pieces(const FaceLoops& loops, const FacePieces& pieces, const MeshPart& mesh_part,
                                       const MeshDomains& mesh_domains, int seam_passes, const CancelToken* cancel);

}  // namespace bicameral
