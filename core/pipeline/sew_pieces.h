// File: sew_pieces.h
// The meshes of a group's faces as one mesh, and one mesh as the meshes of
// the CAD faces it covers: the two halves of mesh_group around the seams'
// smoothing. Node ids are what tie pieces together: a node on an edge two
// pieces share has one global id, so it is kept once.
#pragma once

#include <functional>
#include <vector>

#include "core/mesh/face_mesh.h"

namespace bicameral {

// The pieces' nodes, each id once (first piece first, in node order), and
// all their elements and zones in piece order, as face `face_id`.
FaceMesh sew_meshes(const std::vector<FaceMesh>& pieces, int face_id);

// One mesh per id in face_ids (increasing): each element goes to
// face_of_element(its centroid); every mesh keeps only the nodes its
// elements use, in the merged mesh's order. Elements whose face is not in
// face_ids are dropped.
std::vector<FaceMesh> split_by_face(const FaceMesh& merged, const std::vector<int>& face_ids,
                                    const std::function<int(const Vec3&)>& face_of_point);

}  // namespace bicameral
