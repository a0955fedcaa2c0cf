// File: check_embedding.h
// Is a flattening one-to-one? A piecewise-linear map of a face whose
// triangles all keep their orientation covers each chart point as many times
// as the boundary winds around it; if the boundary loops are simple and
// disjoint that is once or never, so the map is a bijection onto its image.
// Both tests use the exact orient2d (core/geom/predicates.h).
#pragma once

#include <cstddef>
#include <vector>

#include "core/flatten/face_disc.h"

namespace bicameral {

struct EmbeddingCheck {
  std::size_t flipped = 0;             // real triangles not strictly counter-clockwise
  std::size_t boundary_crossings = 0;  // pairs of loop segments that touch or cross
  bool ok() const { return flipped == 0 && boundary_crossings == 0; }
};

// @param[in] uv    #disc.points chart coordinates
// @param[in] disc  the disc; its virtual triangles are not checked (they
//                  only fill holes), its real boundary loops are
// @return the counts; O(#F + #boundary) with a uniform grid over the loops.
EmbeddingCheck check_embedding(const std::vector<Vec2>& uv, const FaceDisc& disc);

}  // namespace bicameral
