// File: surface.h
// The input of the pipeline: a tessellated surface whose triangles are tagged
// by CAD face. Plain data; the validate stage checks it before anything else.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

struct Surface {
  // #N node positions.
  std::vector<Vec3> nodes;
  // #T triangles, node indices counter-clockwise seen from the face's outside.
  std::vector<std::array<int, 3>> triangles;
  // #T CAD face id of each triangle (>= 1), or empty: faces are then found
  // by the feature angle.
  std::vector<int> face_ids;
  // Nodes known to be CAD vertices (e.g. nodes on MSH point entities). Optional;
  // topology adds the vertices it finds itself.
  std::vector<int> corner_hints;
};

}  // namespace bicameral
