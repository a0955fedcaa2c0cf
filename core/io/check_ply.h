// File: check_ply.h
// Pre-check of PLY bytes before OpenMesh sees them. OpenMesh sizes its
// arrays from the header and trusts list lengths, so the header is parsed
// here and the whole body walked once (ASCII or binary, either endianness):
// every count must fit the bytes that are left and every face index must
// name a vertex.
#pragma once

#include <cstddef>
#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace bicameral {

struct PlyInfo {
  bool binary = false;
  std::size_t vertex_count = 0;
  std::size_t face_count = 0;
  // The face element has a scalar integer property "face_id" (OpenMesh reads
  // it as a custom property of the same C++ type).
  bool has_face_id = false;
  // Its PLY type name ("int", "uint", "short", ...), when present.
  std::string face_id_type;
};

// What the header says, or InvalidArgument naming the problem: empty input,
// bad header line, no vertex/face element, counts that do not fit the
// input, truncated body, a list length or face index out of range.
absl::StatusOr<PlyInfo> check_ply(absl::string_view bytes);

}  // namespace bicameral
