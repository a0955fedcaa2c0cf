// File: face_loops.h
// A face's boundary as the chambers and the front mesher take it: its loops
// of boundary nodes in the face's chart, outer loop first and
// counter-clockwise, holes clockwise, and each face-interior source as an
// embedded node that no loop uses.
#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/boundary/loop_segments.h"
#include "core/boundary/virtual_geometry.h"
#include "core/flatten/face_chart.h"
#include "core/mesh/planar_domain.h"

namespace bicameral {

struct FaceLoops {
  PlanarDomain domain;
  std::vector<std::int64_t> node_ids;  // global id of each loop node
  std::vector<Vec3> points3;           // output 3D position of each loop node (on its curve)
  std::vector<Vec3> moved3;            // points3 less the node's point on the input
  std::size_t boundary_nodes = 0;      // loop nodes; embedded nodes follow them in domain.points
  std::vector<int> embedded_source;    // index in VirtualGeometry::sources of each embedded node

  // The loops alone: the domain without its embedded nodes.
  PlanarDomain boundary() const;
};

// @param[in] face_index  index into the topology's faces
// @param[in] loops       the loops the face is meshed on (face_loop_nodes(),
//                        or a quad face's coarse loops)
// @return the loops; Internal for a loop of fewer than 3 nodes,
//         FailedPrecondition for a loop oriented against the face.
absl::StatusOr<FaceLoops> face_loops(const TopoFace& face, int face_index, const FaceChart& chart,
                                     const std::vector<std::vector<LoopNode>>& loops, const VirtualGeometry& vg);

}  // namespace bicameral
