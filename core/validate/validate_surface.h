// File: validate_surface.h
// The first stage of the pipeline: checks an untrusted Surface (from a file
// or a request) before anything is meshed, and says exactly which field is
// wrong, e.g. "surface.triangles[3][1] = 57 is out of range [0, 40)".
#pragma once

#include <cstddef>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"
#include "core/mesh/surface.h"

namespace bicameral {

// Caps on the work one request may ask for.
struct SurfaceLimits {
  std::size_t max_triangles = 5'000'000;
  std::size_t max_nodes = 10'000'000;
};

// OK, or the first problem found, in this order:
//   ResourceExhausted: more triangles or nodes than `limits` (names the
//     limit and the count).
//   InvalidArgument, with the field path and the offending value:
//     * no triangles;
//     * face_ids neither empty nor one per triangle;
//     * a coordinate that is NaN or infinite;
//     * a corner hint out of range;
//     * a triangle index out of range, or repeated within the triangle;
//     * a face id below 1;
//     * a degenerate triangle: exactly collinear nodes, or
//       area <= 1e-12 * (longest edge)^2;
//     * two triangles on the same node set;
//     * an edge shared by more than two triangles of the same face (edges of
//       different faces may meet in threes or more: shell T-junctions);
//     * an interior edge of a face used in the same direction by both of its
//       triangles (inconsistent orientation);
//     * two triangles of a face folded back onto each other across their
//       edge (normals within 1 degree of opposite: the face overlaps itself);
//     * two used nodes with exactly the same coordinates;
//     * a triangle facing against the rest of its face where the face lies
//       in one plane (nodes within 1e-5 of its extent of the plane).
// Without face ids the whole surface counts as one face for orientation,
// but 3+ triangles on an edge are accepted (faces are not known yet).
// O(n log n) time; polls `cancel` (may be null) and returns its status.
absl::Status validate_surface(const Surface& s, const SurfaceLimits& limits, const CancelToken* cancel = nullptr);

}  // namespace bicameral
