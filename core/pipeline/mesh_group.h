// File: mesh_group.h
// One job of the pipeline: a group of topology faces meshed together and
// handed out as one mesh per CAD face id (topology.h FaceGroup). A whole
// face is its own group and goes through mesh_face unchanged. The pieces of
// a cut or creased face are meshed one by one and sewn into one mesh (their
// shared nodes once), with the nodes along a cut smoothed across it; a face
// merged with a narrow neighbour is meshed once and split back, each
// element to the input face under its centroid.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/pipeline/mesh_face.h"

namespace bicameral {

// @param[in] group  index into prepared.topology.groups
// @return one result per face id of the group that prepared outputs
//         (face_ids_to_mesh), in increasing id order; each result's seconds
//         are the group's; the errors of mesh_face.
absl::StatusOr<std::vector<FaceResult>> mesh_group(const PreparedSurface& prepared, int group,
                                                   const CancelToken* cancel = nullptr);

// The statistics mesh_group gives an output face's mesh (quality against
// the size field, fidelity when the face is curved), for a mesh made
// elsewhere: a client assembling a fan-out over replicas measures every face
// exactly as a single server would have. FaceResult::seconds is this
// measurement's.
// @return InvalidArgument when mesh.face_id is no face of the surface.
absl::StatusOr<FaceResult> measure_face(const PreparedSurface& prepared, FaceMesh mesh);

}  // namespace bicameral
