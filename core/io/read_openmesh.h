// File: read_openmesh.h
// The thin wrapper around OpenMesh 9's readers (STL, OBJ, OFF, PLY). Its
// input must have passed the matching pre-check (check_stl, check_off,
// check_ply, clean_obj): OpenMesh is not safe on malformed bytes.
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/surface.h"

namespace bicameral {

struct OpenMeshInput {
  // Pre-checked bytes.
  std::string_view bytes;
  // OpenMesh's extension: ".stl", ".obj", ".off", ".ply".
  std::string extension;
  // Binary STL (OpenMesh cannot detect it on a stream).
  bool binary_stl = false;
  // Read the PLY face property "face_id" into Surface::face_ids.
  bool read_face_id = false;
};

// The surface OpenMesh reads: polygons fan-triangulated, face ids from the
// PLY property when asked. Coordinates went through float inside OpenMesh.
// OpenMesh splits vertices where the half-edge structure cannot hold a face
// (non-manifold or inconsistently oriented edges); such copies are merged
// back onto the earlier vertex with exactly the same coordinates, so the
// surface keeps its connectivity. InvalidArgument if OpenMesh fails,
// throws, or reads no face.
absl::StatusOr<Surface> read_with_openmesh(const OpenMeshInput& input);

}  // namespace bicameral
