// File: topology.h
// The CAD topology recovered from a tagged tessellation: faces (triangles
// sharing a face id, or regions bounded by feature edges), edges (the curves
// where faces meet or where a face ends) and vertices (the ends of edges).
// Every later stage addresses the surface through these: an edge shared by
// two faces exists once, so it is discretized once and the faces conform.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/cancel.h"
#include "core/mesh/surface.h"

namespace bicameral {

// A CAD vertex: an input node where edges end.
struct TopoVertex {
  int node = -1;           // index into Surface::nodes
  std::vector<int> edges;  // indices into Topology::edges of the edges that end here
};

// A CAD edge: a polyline of input nodes between two vertices (the same vertex
// twice for a closed curve).
struct TopoEdge {
  std::vector<int> nodes;  // input node indices, nodes.front() = vertex v0, nodes.back() = vertex v1
  int v0 = -1, v1 = -1;    // indices into Topology::vertices
  std::vector<int> faces;  // indices into Topology::faces of the faces it bounds (1 = open edge)
  bool closed() const { return v0 == v1; }
};

// One traversal of an edge by a face loop.
struct EdgeUse {
  int edge = -1;         // index into Topology::edges
  bool forward = true;   // true: from nodes.front() to nodes.back()
};

// A closed boundary loop of a face, oriented like the face's triangles: the
// face lies to the left seen from the outside (outer loop counter-clockwise
// about the outward normal, holes clockwise).
struct FaceLoop {
  std::vector<EdgeUse> uses;
};

struct TopoFace {
  int id = 0;                   // CAD face id (Surface::face_ids, or 1.. when found by feature angle)
  std::vector<int> triangles;   // indices into Surface::triangles
  std::vector<FaceLoop> loops;  // every boundary loop; which one is outer is decided geometrically later
};

struct Topology {
  std::vector<TopoVertex> vertices;
  std::vector<TopoEdge> edges;
  std::vector<TopoFace> faces;
  // #T face index (into faces) of each input triangle.
  std::vector<int> triangle_face;
};

struct TopologyOptions {
  // Without face ids: an edge whose dihedral angle exceeds this splits faces.
  double feature_angle_deg = 30.0;
  // A boundary node where the boundary turns by more than this is a vertex.
  double corner_angle_deg = 30.0;
};

// Builds the topology of a validated surface.
// @return FailedPrecondition when a face boundary is not a set of simple
//         loops (a face pinched at a node); the status of `cancel` (polled
//         between stages, may be null).
absl::StatusOr<Topology> build_topology(const Surface& surface, const TopologyOptions& options,
                                        const CancelToken* cancel = nullptr);

}  // namespace bicameral
