// File: write_msh.h
// Writes the meshed surface as Gmsh MSH 4.1 ASCII, read back by gmsh 4.8
// and by read_msh41: one surface entity per face, tagged with its face id.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/mesh/face_mesh.h"

namespace bicameral {

// Layout:
//   $MeshFormat 4.1 0 8
//   $Entities: one surface per face (tag = face_id, its bounding box, no
//     physical tags, no bounding curves)
//   $Nodes: each global node once, in the block of the first face that has
//     it; node tag = global id + 1; coordinates with %.17g
//   $Elements: one block per face (type 2 triangles or 3 quads), element
//     tags 1..E in face order
//   $ElementData "bicameral:zone" (0 residual, 1 chamber) when any element
//     is in a chamber.
// InvalidArgument for an inconsistent face mesh (see global_nodes.h), a
// face id < 1 or two faces with the same id; DataLoss if the stream fails.
absl::Status write_msh41(const std::vector<FaceMesh>& faces, std::ostream& out);

// The same into the file at `path`; the I/O error names the path.
absl::Status write_msh41(const std::vector<FaceMesh>& faces, const std::string& path);

}  // namespace bicameral
