// File: check_stl.h
// Pre-check of STL bytes before OpenMesh sees them: decides ASCII or binary
// (OpenMesh cannot tell from a stream) and rejects sizes that do not fit the
// binary header, so a malformed file never reaches its reader.
#pragma once


#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace bicameral {

enum class StlEncoding { kAscii, kBinary };

// The encoding of `bytes`, or InvalidArgument when they are empty, or a
// binary STL whose triangle count does not match its size (84 + 50 n bytes).
absl::StatusOr<StlEncoding> check_stl(absl::string_view bytes);

}  // namespace bicameral
