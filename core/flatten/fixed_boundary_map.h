// File: fixed_boundary_map.h
// The guaranteed flattening: the outer loop fixed on a circle by arc length,
// every other node a convex combination of its neighbours (Tutte 1963,
// Floater 1997: a bijection for a disc with a convex boundary and positive
// weights). The weights are the intrinsic blend of Desbrun, Meyer, Alliez
// 2002: discrete conformal (cotangent) and discrete authalic weights.
#pragma once

#include <cstddef>
#include <vector>

#include "absl/status/statusor.h"
#include "core/flatten/face_disc.h"

namespace bicameral {

struct FixedBoundaryOptions {
  // λ of the blend λ·conformal + (1 - λ)·authalic, in [0, 1]. Each family
  // is normalised by its row sum before blending, so λ means the same at any
  // scale (raw authalic weights carry 1/length²). 1 keeps angles best, which
  // is what an isotropic mesher in the chart needs; lower values even out
  // the area scale at the cost of angles.
  double conformal_weight = 1.0;
  // Uniform (Tutte) weights everywhere: the last fallback.
  bool uniform = false;
};

struct FixedBoundaryMap {
  std::vector<Vec2> uv;  // #disc.points chart coordinates
  // Interior nodes whose blended weights were not all positive (an obtuse
  // neighbourhood makes cotangents negative) and which used mean-value
  // weights (Floater 2003), and those that needed uniform weights (a
  // virtual fan triangle too thin for any angle-based weight).
  std::size_t mean_value_rows = 0;
  std::size_t uniform_rows = 0;
};

// One sparse LU solve (two right-hand sides) over the interior nodes.
// @param[in] disc     a disc from make_face_disc
// @param[in] options  the blend
// @return the map (the outer loop on a circle of the loop's own perimeter,
//         counter-clockwise); Internal when the factorisation fails.
absl::StatusOr<FixedBoundaryMap> fixed_boundary_map(const FaceDisc& disc, const FixedBoundaryOptions& options);

}  // namespace bicameral
