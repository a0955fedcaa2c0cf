// File: write_obj.h
// Writes the meshed surface as Wavefront OBJ, one group per CAD face.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "absl/status/status.h"
#include "core/mesh/face_mesh.h"

namespace bicameral {

// "v x y z" for each global node once (%.17g), then per face a group
// "g face_<id>" with its elements as "f a b c [d]" (1-based). Zones are not
// written (OBJ has no cell data). InvalidArgument for an inconsistent face
// mesh (see global_nodes.h); DataLoss if the stream fails.
absl::Status write_obj(const std::vector<FaceMesh>& faces, std::ostream& out);

// The same into the file at `path`; the I/O error names the path.
absl::Status write_obj(const std::vector<FaceMesh>& faces, const std::string& path);

}  // namespace bicameral
