// File: validate_sizing.h
// Checks of the sizing request that need no geometry: every number finite
// and in range, every enum meaningful. Messages name the field path as the
// proto spells it, e.g. "sizing.local_controls[2].radius must be > 0 (got -1)".
#pragma once

#include "absl/status/status.h"
#include "core/mesh/sizing_request.h"

namespace bicameral {

// @return InvalidArgument naming the first bad field.
absl::Status validate_sizing(const SizingRequest& sizing);

}  // namespace bicameral
