// File: read_surface.h
// Surface import: the one entry point for files and for bytes received by
// the server. STL, OBJ, OFF and PLY go through OpenMesh after a pre-check
// of the bytes; MSH 4.1 through our own reader (read_msh.h).
#pragma once

#include <string>
#include <string_view>

#include "absl/status/statusor.h"
#include "core/mesh/surface.h"

namespace bicameral {

// Reads `bytes` in `format`: "stl" (ASCII or binary), "obj", "off" (ASCII;
// binary OFF is rejected), "ply" (ASCII or binary; an integer face property
// "face_id" becomes Surface::face_ids) or "msh" (4.1 ASCII). Case does not
// matter, a leading '.' is allowed. Polygons are split into triangles by fan.
// InvalidArgument for an unknown format or malformed bytes (never a crash).
// Note: OpenMesh reads coordinates as float; MSH keeps doubles. The result
// is not validated: run validate_surface on it.
absl::StatusOr<Surface> read_surface_bytes(std::string_view bytes, std::string_view format);

// Reads the file at `path`, the format taken from its extension
// (.stl .obj .off .ply .msh, any case). NotFound if the file does not exist.
absl::StatusOr<Surface> read_surface_file(const std::string& path);

}  // namespace bicameral
