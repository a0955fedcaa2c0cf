// File: clean_obj.h
// Pre-check of OBJ text before OpenMesh sees it. OBJ is loose (relative
// indices, texture/normal refs, material libraries that a reader would open
// from disk), so only what a surface needs is kept: "v x y z" and
// "f i j k ..." with absolute 1-based vertex indices, checked in range.
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace bicameral {

// The reduced OBJ text, or InvalidArgument naming the line: empty input,
// short or non-numeric vertex, a face with < 3 vertices, an index that is
// 0, not a number or outside the vertices, no faces at all.
absl::StatusOr<std::string> clean_obj(absl::string_view text);

}  // namespace bicameral
