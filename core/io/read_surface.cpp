// File: read_surface.cpp
// See read_surface.h. Everything is read from memory: files are loaded
// whole, so both entry points share one path and one set of checks.
#include "core/io/read_surface.h"

#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/strip.h"
#include "core/io/check_off.h"
#include "core/io/check_ply.h"
#include "core/io/check_stl.h"
#include "core/io/clean_obj.h"
#include "core/io/file_bytes.h"
#include "core/io/read_msh.h"
#include "core/io/read_openmesh.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

absl::StatusOr<Surface> read_surface_bytes(std::string_view std_bytes, std::string_view std_format) {
  // Debian's abseil has its own string_view type, not an alias of std's.
  const absl::string_view bytes(std_bytes.data(), std_bytes.size());
  const absl::string_view format(std_format.data(), std_format.size());
  const std::string f = absl::AsciiStrToLower(absl::StripPrefix(format, "."));
  if (f == "msh") return read_msh41(std_bytes);
  OpenMeshInput input;
  input.extension = absl::StrCat(".", f);
  std::string cleaned;  // keeps pre-checked text alive for OpenMesh
  if (f == "stl") {
    BICAMERAL_ASSIGN_OR_RETURN(const StlEncoding encoding, check_stl(bytes));
    input.bytes = std_bytes;
    input.binary_stl = encoding == StlEncoding::kBinary;
  } else if (f == "off") {
    BICAMERAL_ASSIGN_OR_RETURN(cleaned, check_off(bytes));
    input.bytes = cleaned;
  } else if (f == "obj") {
    BICAMERAL_ASSIGN_OR_RETURN(cleaned, clean_obj(bytes));
    input.bytes = cleaned;
  } else if (f == "ply") {
    BICAMERAL_ASSIGN_OR_RETURN(const PlyInfo info, check_ply(bytes));
    input.bytes = std_bytes;
    input.read_face_id = info.has_face_id;
  } else {
    return absl::InvalidArgumentError(absl::StrCat("unknown surface format '", format.substr(0, 40),
                                                   "' (expected stl, obj, off, ply or msh)"));
  }
  return read_with_openmesh(input);
}

absl::StatusOr<Surface> read_surface_file(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  const std::size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
    return absl::InvalidArgumentError(absl::StrCat("'", path, "' has no extension to tell its format"));
  }
  const std::string extension = absl::AsciiStrToLower(path.substr(dot + 1));
  if (extension != "stl" && extension != "obj" && extension != "off" && extension != "ply" && extension != "msh") {
    return absl::InvalidArgumentError(absl::StrCat("unknown surface format '.", extension, "' of '", path, "'"));
  }
  BICAMERAL_ASSIGN_OR_RETURN(const std::string bytes, read_file_bytes(path));
  absl::StatusOr<Surface> surface = read_surface_bytes(bytes, extension);
  if (!surface.ok()) {
    return absl::Status(surface.status().code(), absl::StrCat(path, ": ", surface.status().message()));
  }
  return surface;
}

}  // namespace bicameral
