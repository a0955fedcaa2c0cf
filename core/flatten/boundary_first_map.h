// File: boundary_first_map.h
// The free-boundary conformal flattening used first: Boundary First
// Flattening (Sawhney, Crane, "Boundary First Flattening", ACM TOG 2017)
// with boundary lengths kept, i.e. the conformal map of least area
// distortion for the face's own boundary.
//
//   1. Scale factor: the Poisson problem A u = -Ω on interior nodes (A the
//      cotangent Laplacian, Ω the angle defect), u = 0 on the outer loop.
//   2. Its boundary flux h = (A u) on the outer loop bends the boundary:
//      flat turning angles k~ = k + h (k = π - angle sum), which add up to
//      2π by Gauss-Bonnet; the loop is laid out with its 3D edge lengths,
//      closed by the least change of lengths (a 2x2 solve).
//   3. Interior: harmonic extension of both coordinates (the coordinates of
//      a conformal map are harmonic, so this recovers it).
//
// All three solves share one sparse LDLᵀ factorisation of A on the
// interior nodes (#V unknowns, not LSCM's 2·#V), which is what makes a
// 10^5-triangle face flatten in well under a second. Developable faces
// (Ω = 0) unroll isometrically. Not guaranteed one-to-one (a strongly
// non-convex boundary can fold the harmonic extension): flatten_face checks.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/flatten/face_disc.h"

namespace bicameral {

// @param[in] disc  a disc from make_face_disc
// @return #disc.points chart coordinates, the outer loop counter-clockwise;
//         Internal when the factorisation fails (a degenerate tessellation).
absl::StatusOr<std::vector<Vec2>> boundary_first_map(const FaceDisc& disc);

}  // namespace bicameral
