// File: loop_segments.h
// A face's boundary loops as node sequences, and the paper's loop segments:
// for each local chamber, the part of each loop inside its zone of
// influence, bounded by its soft points. The chamber mesher advances fronts
// from these; a face-interior source gives a one-point loop.
#pragma once

#include <cstdint>
#include <vector>

#include "absl/status/statusor.h"
#include "core/boundary/virtual_geometry.h"
#include "core/topology/topology.h"

namespace bicameral {

// One boundary node of a face loop.
struct LoopNode {
  std::int64_t id = -1;  // global node id
  Vec3 point = Vec3::Zero();        // on the input polyline
  Vec3 curve_point = Vec3::Zero();  // the output position (EdgeDiscretization::curve_points)
  int edge = -1;         // the edge it was taken from
  std::size_t index = 0; // its index in that edge's discretization
  // How far the output moves the node off the input.
  Vec3 moved() const { return curve_point - point; }
};

// The nodes of each loop of a face in loop order (each use without its last
// node, which starts the next use). FailedPrecondition when a node repeats.
absl::StatusOr<std::vector<std::vector<LoopNode>>> face_loop_nodes(const TopoFace& face,
                                                                   const BoundaryDiscretization& boundary);

struct LoopSegment {
  int control = -1;  // index of the local control
  // Index into the face's loops; -1 for the one-point loop of a
  // face-interior source.
  int loop = -1;
  // Positions in that loop (indices into face_loop_nodes()[loop]) of the
  // nodes inside the zone, in loop order; a segment that wraps past the
  // loop's first node continues from its start.
  std::vector<int> nodes;
  bool whole_loop = false;          // the entire loop lies in the zone
  Vec3 point = Vec3::Zero();        // one-point loop: the source
};

// The loop segments of one face for every control that reaches it.
std::vector<LoopSegment> find_loop_segments(int face_index, const std::vector<std::vector<LoopNode>>& loops,
                                            const BoundaryDiscretization& boundary, const VirtualGeometry& vg,
                                            const std::vector<LocalControl>& controls);

}  // namespace bicameral
