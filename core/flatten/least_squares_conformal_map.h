// File: least_squares_conformal_map.h
// The free-boundary discrete conformal map of a disc: least-squares
// conformal maps (Lévy, Petitjean, Ray, Maillot 2002), equal to the
// natural-boundary conformal energy E_D - Area of Desbrun, Meyer, Alliez
// 2002. It unrolls developable faces (cylinders, cones) isometrically and
// keeps the boundary's own shape, so the map is close to conformal up to
// the face's corners; but it may fold, so flatten_face checks it.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/flatten/face_disc.h"

namespace bicameral {

// Minimises Σ_t area_t |∇v - R90 ∇u|² over all triangles of the disc (real
// and virtual), with two far-apart outer-loop nodes pinned, in one sparse
// LDLᵀ solve over 2·#V unknowns.
// @param[in] disc  a disc from make_face_disc
// @return #disc.points chart coordinates (orientation-preserving when the
//         map does not fold, scale about that of the face); Internal when
//         the factorisation fails (a degenerate tessellation).
absl::StatusOr<std::vector<Vec2>> least_squares_conformal_map(const FaceDisc& disc);

}  // namespace bicameral
