// File: write_msh.h
// Writes the meshed surface as Gmsh MSH 4.1, ASCII or binary, read back by
// gmsh 4.8 and by read_msh41: one surface entity per face, tagged with its
// face id.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/parallel_runner.h"

namespace bicameral {

struct MshWriteOptions {
  // MSH 4.1 binary (file type 1, data size 8, this machine's byte order,
  // which the endianness word after the header tells readers).
  bool binary = false;
  // Formats the ASCII nodes and elements in blocks on these threads (may be
  // empty); the bytes are the same with any runner.
  ParallelRunner parallel;
};

// Layout:
//   $MeshFormat 4.1 0 8 (binary: 4.1 1 8 and the int 1)
//   $Entities: one surface per face (tag = face_id, its bounding box, no
//     physical tags, no bounding curves)
//   $Nodes: each global node once, in the block of the first face that has
//     it; node tags 1..N dense, in the order the faces first mention the
//     nodes (global_nodes.h), so each block's tags ascend; coordinates %.17g
//   $Elements: one block per face (type 2 triangles or 3 quads), element
//     tags 1..E in face order
//   $ElementData "bicameral:zone" (0 residual, 1 chamber) when any element
//     is in a chamber.
// InvalidArgument for an inconsistent face mesh (see global_nodes.h), a
// face id < 1 or two faces with the same id; DataLoss if the stream fails.
absl::Status write_msh41(const std::vector<FaceMesh>& faces, std::ostream& out, const MshWriteOptions& options = {});

// The same into the file at `path`; the I/O error names the path.
absl::Status write_msh41(const std::vector<FaceMesh>& faces, const std::string& path,
                         const MshWriteOptions& options = {});

}  // namespace bicameral
