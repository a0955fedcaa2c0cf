// File: map_back.h
// A face's planar mesh back on the surface: every node through the chart,
// except those whose 3D position is known exactly (boundary nodes, shared
// with the neighbouring faces, and the sources of face-interior controls),
// and global node ids: a shared node keeps its own, every other node gets
// the next id of the face's range. Chart nodes right beside an exact node
// that the output moves off the input (NodeOrigin::moved) follow it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/flatten/face_chart.h"
#include "core/mesh/face_mesh.h"

namespace bicameral {

// Where a node of a planar mesh comes from.
struct NodeOrigin {
  std::int64_t id = -1;       // >= 0: a node shared with other faces, with this global id
  bool exact = false;         // point is the node's exact 3D position
  Vec3 point = Vec3::Zero();
  // How far the output moves an exact node off the input (a boundary node
  // from its chord onto its curve): the chart's nodes beside it follow.
  Vec3 moved = Vec3::Zero();
};

struct PlanarFaceMesh {
  ElementType element_type = ElementType::kTriangle;
  std::vector<Vec2> points;
  std::vector<NodeOrigin> origins;  // #points, or fewer: the nodes beyond come from the chart only
  std::vector<int> elements;        // 3 or 4 indices per element, counter-clockwise
  std::vector<Zone> zones;          // #elements
};

// @param[in] first_id  the id of the face's first node without an id of its own;
//                      the others follow in point order
// @param[in] on_surface  nodes go to chart.to_surface (the smooth surface
//                      the input samples; the sources too) instead of
//                      to_3d (the input's facets); a boundary node keeps its
//                      exact point, and the nodes beside it follow the
//                      difference
FaceMesh map_back(int face_id, PlanarFaceMesh planar, const FaceChart& chart, std::int64_t first_id,
                  bool on_surface = false);

}  // namespace bicameral
