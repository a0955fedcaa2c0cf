// File: check_off.h
// Pre-check of OFF text before OpenMesh sees it. OpenMesh 9 trusts the header
// counts (empty input made it allocate 1.76 GB), breaks on binary OFF and
// reads nothing when the counts share the "OFF" line; so the whole file is
// checked here and handed back in the layout OpenMesh reads.
#pragma once

#include <string>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace bicameral {

// The OFF text re-laid out for OpenMesh (header keyword, counts and body on
// their own lines; each vertex line its position, each face line its count
// and indices, under the keyword OFF), or InvalidArgument naming the line
// that is wrong: empty input, binary OFF, unsupported variants (4OFF,
// nOFF), counts that do not fit the file, short vertex lines, faces with
// < 3 vertices or an index outside [0, #vertices).
absl::StatusOr<std::string> check_off(absl::string_view text);

}  // namespace bicameral
