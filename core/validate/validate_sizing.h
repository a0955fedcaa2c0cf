// File: validate_sizing.h
// Checks of the sizing request that need no geometry: every number finite
// and in range, every enum meaningful. Messages name the field path as the
// proto spells it, e.g. "sizing.local_controls[2].radius must be > 0 (got -1)".
#pragma once

#include <cstddef>

#include "absl/status/status.h"
#include "core/mesh/sizing_request.h"

namespace bicameral {

// Caps on the counts of a sizing request, part of the API (mesher.proto says
// them): past one, the request is refused before anything is built. A
// chamber of 1,000 layers of one size holds about 6 million triangles, and
// 10,000 controls is a hot spot every 2 units on a 200 x 200 part.
struct SizingLimits {
  std::size_t max_controls = 10'000;  // sizing.local_controls
  std::size_t max_layers = 1'000;     // layers.count and layers.layer_radii of one control
};

// @return InvalidArgument naming the first bad field (counts first, then
//         every value; a topology_ref below 0 included).
absl::Status validate_sizing(const SizingRequest& sizing, const SizingLimits& limits = {});

}  // namespace bicameral
