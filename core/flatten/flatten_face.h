// File: flatten_face.h
// The flattening of one curved face (DESIGN.md §5): its tessellation made a
// disc (face_disc.h), mapped to the plane, checked to be one-to-one.
//
// Order of attempts, each checked with check_embedding.h:
//   1. free boundary, conformal, by Boundary First Flattening
//      (boundary_first_map.h): keeps the face's corners and boundary
//      lengths and unrolls developable faces without distortion, which is
//      what meshing with an isotropic size in the chart wants; one scalar
//      factorisation;
//   2. free boundary, least-squares conformal (least_squares_conformal_map.h), on
//      faces of at most 30,000 nodes: the same goal by another route;
//   3. outer loop fixed on a circle with the conformal/authalic blend
//      (fixed_boundary_map.h): bijective by construction for positive
//      weights, and rows with a non-positive blended weight use mean-value
//      weights, which are always positive;
//   4. the same with uniform (Tutte) weights, in case rounding broke 3.
// A face that none of them flattens is an Internal error.
#pragma once

#include <cstddef>
#include <vector>

#include "absl/status/statusor.h"
#include "core/flatten/face_disc.h"
#include "core/flatten/fixed_boundary_map.h"

namespace bicameral {

enum class FlattenMethod { kBoundaryFirst, kLeastSquaresConformal, kFixedBlend, kFixedUniform };

struct FlattenOptions {
  bool try_free_boundary = true;  // false: start at attempt 3
  FixedBoundaryOptions fixed;     // the blend of attempt 3
};

struct Flattening {
  FaceDisc disc;
  // #disc.points chart coordinates, scaled so that the real triangles cover
  // the same area in the chart as on the surface and centred on the origin.
  std::vector<Vec2> uv;
  FlattenMethod method = FlattenMethod::kBoundaryFirst;
  // What the attempts before the accepted one found wrong (0 when the
  // first one was accepted): flipped triangles and boundary crossings.
  std::size_t rejected_flips = 0;
  std::size_t rejected_crossings = 0;
  // Of the accepted fixed-boundary map: rows on mean-value/uniform weights.
  std::size_t mean_value_rows = 0;
  std::size_t uniform_rows = 0;
};

// @param[in] surface  the validated surface
// @param[in] face     one face of it (curved; planar faces do not need this)
// @param[in] options  which attempts, and the blend
// @return the flattening, one-to-one on the real triangles (0 flipped, 0
//         boundary crossings); FailedPrecondition (from make_face_disc)
//         naming the face when it is not a disc with holes; Internal when
//         every attempt fails.
absl::StatusOr<Flattening> flatten_face(const Surface& surface, const TopoFace& face,
                                        const FlattenOptions& options = {});

}  // namespace bicameral
