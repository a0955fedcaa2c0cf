// File: virtual_geometry.h
// The paper's virtual geometry: how local controls reach the boundary.
//
// Each control resolves to a SourcePoint (a CAD vertex, a point inside an
// edge, or a point inside a face). Where its zone of influence (radius R,
// measured by arc length along the edges from the source) ends on an edge,
// a SoftPoint is made; soft points become virtual vertices that split the
// parent edge into SubEdges for meshing only (the parent edge, its faces and
// its nodes stay whole). Two zones that overlap on one edge give one soft
// point at the middle of their overlap. Each edge then gets the bicameral
// size law of every control that reaches it (DESIGN.md §3).
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "core/boundary/boundary_discretization.h"
#include "core/mesh/sizing_request.h"
#include "core/sizing/chamber_size_field.h"
#include "core/sizing/edge_size_law.h"

namespace bicameral {

inline constexpr double kUnreached = std::numeric_limits<double>::infinity();

// A local control resolved onto the topology.
struct SourcePoint {
  int control = -1;        // index into SizingRequest::local_controls
  SourceKind kind = SourceKind::kFacePoint;
  Vec3 position = Vec3::Zero();  // on the surface
  int vertex = -1;         // kFaceVertex: index into Topology::vertices
  int edge = -1;           // kEdgePoint: index into Topology::edges ...
  double arc = 0;          //   ... and the arc length of the source on it
  int face = -1;           // kFacePoint: index into Topology::faces
};

// Where a zone of influence ends on an edge (after merging overlaps).
struct SoftPoint {
  int edge = -1;
  double arc = 0;              // arc length from the edge's first node
  std::vector<int> controls;   // the controls whose zones end here (two when merged)
};

// A node the discretization must place exactly: a soft point, or the source
// of an edge-interior control.
struct VirtualVertex {
  enum class Kind { kSoftPoint, kSource };
  int edge = -1;
  double arc = 0;
  Kind kind = Kind::kSoftPoint;
};

// A piece of a parent edge between two consecutive (real or virtual)
// vertices: nodes [first_node, last_node] of the edge's discretization.
struct SubEdge {
  int edge = -1;
  std::size_t first_node = 0, last_node = 0;
};

struct VirtualGeometry {
  std::vector<SourcePoint> sources;            // one per control, same order
  std::vector<EdgeSizeLaw> laws;               // one per control, same order
  // One per control: its layered chamber's law (chamber_size_field.h), null
  // for a control without layers.
  std::vector<std::shared_ptr<const LayeredLaw>> layered;
  // layered[control], null past its end (a geometry built by hand).
  const LayeredLaw* layered_of(int control) const {
    return control >= 0 && static_cast<std::size_t>(control) < layered.size() ? layered[control].get() : nullptr;
  }
  // One per control: the spacing of a square-grid corner chamber's sides
  // inside R, in units of its local size (quad_corner.h); 1 elsewhere.
  std::vector<double> side_factors;
  std::vector<SoftPoint> soft_points;
  std::vector<std::vector<VirtualVertex>> virtual_vertices;  // per edge, by arc
  // [control][edge]: distance along the edges from the source to the edge's
  // first and last node (kUnreached when the zone does not travel there).
  std::vector<std::vector<std::array<double, 2>>> edge_end_distance;
  std::vector<EdgeSizeProfile> profiles;       // per edge
  std::vector<std::vector<int>> edge_controls; // per edge: controls whose law reaches it
};

// The sub-edges of one discretized edge (split at its virtual vertices).
std::vector<SubEdge> sub_edges(int edge, const EdgeDiscretization& discretization);

}  // namespace bicameral
