// File: boundary_discretization.h
// The nodes of every CAD edge, computed once for the whole surface: faces
// that share an edge take their boundary nodes (and global node ids) from
// here, so the assembled mesh conforms across shared edges.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/geom/vec.h"

namespace bicameral {

// How one edge is to be discretized.
struct EdgeSizeProfile {
  // Target size at arc length s from the edge's first node.
  std::function<double(double s)> size;
  // Arc lengths of virtual vertices: the edge is split there into sub-edges,
  // each discretized on its own, so that a node lands exactly on each one.
  std::vector<double> virtual_vertices;
  // Arc lengths where the size law has kinks (integration breakpoints).
  std::vector<double> kinks;
};

struct EdgeDiscretization {
  std::vector<std::int64_t> node_ids;  // global ids, first and last are the edge's vertices
  std::vector<Vec3> points;            // positions on the input polyline
  // The output positions: on the curve the polyline samples
  // (Polyline3::curve_point_at), the points themselves on a seam. The
  // charts take `points`, which lie on the input triangles.
  std::vector<Vec3> curve_points;
  std::vector<double> arc;             // arc length of each node from the first
  std::vector<double> target;          // the profile's size at each node
  // Indices of the nodes placed on virtual vertices, increasing.
  std::vector<std::size_t> virtual_vertex_nodes;
};

struct BoundaryDiscretization {
  std::vector<EdgeDiscretization> edges;  // one per Topology::edges entry
  // Global ids [0, node_count) belong to boundary nodes: vertex v has id v.
  std::int64_t node_count = 0;
};

}  // namespace bicameral
