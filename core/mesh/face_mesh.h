// File: face_mesh.h
// The output of the pipeline for one CAD face: nodes with global ids (shared
// nodes on edges carry the same id in every face, so faces conform) and
// elements (triangles or quads) over local node indices.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

enum class ElementType { kTriangle, kQuad };

// Which chamber of the bicameral mesh an element belongs to.
enum class Zone : std::uint8_t { kResidual = 0, kChamber = 1 };

struct FaceMesh {
  int face_id = 0;
  ElementType element_type = ElementType::kTriangle;
  // #n global node ids, unique across the whole surface mesh.
  std::vector<std::int64_t> node_ids;
  // #n node positions, same order as node_ids.
  std::vector<Vec3> nodes;
  // #e * k local node indices (k = 3 or 4), counter-clockwise seen from the
  // outside of the face (same orientation as its input triangles).
  std::vector<int> elements;
  // #e zone of each element.
  std::vector<Zone> zones;

  int nodes_per_element() const { return element_type == ElementType::kQuad ? 4 : 3; }
  std::size_t element_count() const { return elements.size() / nodes_per_element(); }
};

}  // namespace bicameral
