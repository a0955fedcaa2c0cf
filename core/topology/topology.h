// File: topology.h
// The CAD topology recovered from a tagged tessellation: faces (triangles
// sharing a face id, or regions bounded by feature edges), edges (the curves
// where faces meet or where a face ends) and vertices (the ends of edges).
// Every later stage addresses the surface through these: an edge shared by
// two faces exists once, so it is discretized once and the faces conform.
//
// A face here is what one chart is meshed in; the output has one mesh per
// CAD face id (FaceGroup). Usually the two are the same. A tagged face with
// creases is several faces of one id, split at the creases (face_regions.h);
// a closed face (no boundary, or a handle) is cut into pieces that flatten
// (cut_closed_faces.h); a face narrower than the small-feature tolerance is
// merged with a neighbour into one face of two ids (merge_narrow_faces.h).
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
  // A cut through a closed face (cut_closed_faces.h), not a curve of the
  // input: its pieces are sewn back after meshing and its nodes smoothed
  // across it, so it is no feature (no curvature of its own, no corners).
  bool seam = false;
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
  // CAD face id (Surface::face_ids, or 1.. when found by feature angle); for
  // a merged face, the id of its largest input face.
  int id = 0;
  std::vector<int> triangles;   // indices into Surface::triangles
  std::vector<FaceLoop> loops;  // every boundary loop; which one is outer is decided geometrically later
};

// The faces meshed in one job and the CAD faces their mesh is split into:
// each output face id is one mesh, made from every face of its group. Most
// groups are one face of one id.
struct FaceGroup {
  std::vector<int> faces;     // indices into Topology::faces, increasing
  std::vector<int> face_ids;  // CAD face ids, increasing
};

struct Topology {
  std::vector<TopoVertex> vertices;
  std::vector<TopoEdge> edges;
  std::vector<TopoFace> faces;
  // #T face index (into faces) of each input triangle.
  std::vector<int> triangle_face;
  // #T CAD face id of each input triangle (the output face it lies on).
  std::vector<int> triangle_face_id;
  // Every face in exactly one group; groups in order of their first face.
  std::vector<FaceGroup> groups;
  // Index into groups of each face.
  std::vector<int> face_group;
};

// A point the cuts of closed faces keep clear of where they can (a local
// control's source, by its radius of influence and size).
struct CutClearance {
  Vec3 point = Vec3::Zero();
  double radius = 0;
};

struct TopologyOptions {
  // An edge inside a face (or, without face ids, anywhere) whose dihedral
  // angle exceeds this is a crease that splits the face, unless it is one
  // fold of a coarsely tessellated fillet (face_regions.h).
  double feature_angle_deg = 30.0;
  // A boundary node where the boundary turns by more than this is a vertex.
  double corner_angle_deg = 30.0;
  // Faces narrower than this are merged into a neighbour (0: never).
  double small_feature_tolerance = 0.0;
  // build_cut_topology: where the cuts keep away from.
  std::vector<CutClearance> cut_clearance;
};

// Builds the topology of a validated surface. A face that cannot be
// flattened (closed, or with a handle) is left whole: the flattening
// refuses it (build_cut_topology cuts it instead).
// @return FailedPrecondition when a face boundary is not a set of simple
//         loops (a face pinched at a node); the status of `cancel` (polled
//         between stages, may be null).
absl::StatusOr<Topology> build_topology(const Surface& surface, const TopologyOptions& options,
                                        const CancelToken* cancel = nullptr);

// build_topology after cutting every face that cannot be flattened into
// pieces that can (cut_closed_faces.h). The cut faces' triangles are split
// along the cuts, so the topology indexes a new surface: *surface is
// replaced by it (nodes appended, face_ids set) when a face was cut, and
// left untouched otherwise.
absl::StatusOr<Topology> build_cut_topology(Surface* surface, const TopologyOptions& options,
                                            const CancelToken* cancel = nullptr);

}  // namespace bicameral
