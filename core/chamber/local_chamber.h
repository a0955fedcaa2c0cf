// File: local_chamber.h
// The paper's local chamber (chamber I) in a face's 2D chart, as plain data:
// what one chamber is asked to mesh (LocalChamber), the ideal layered mesh
// of it before any truncation (ChamberTemplate), and what is left of every
// chamber of a face after the layers advanced together and stopped where
// they met each other or the boundary (ChamberMesh).
//
// Node indexing shared by all stages of core/chamber: the face's points are
// the points of its PlanarDomain (boundary loop nodes, outer loop and holes);
// chamber nodes that are not boundary nodes are appended after them.
#pragma once

#include <array>
#include <vector>

#include "core/geom/vec.h"
#include "core/mesh/sizing_request.h"
#include "core/sizing/chamber_layers.h"

namespace bicameral {

// One local control seen from one face, in the face's chart.
struct LocalChamber {
  int control = -1;  // index into SizingRequest::local_controls
  SourceKind kind = SourceKind::kFacePoint;
  Vec2 source = Vec2::Zero();  // the source point in the chart
  // Edge-based chambers (vertex and edge-interior sources): the boundary
  // node at the source, and the boundary nodes inside the zone on each side
  // of it, nearest first, as indices into the face's domain points. side_b
  // follows the source in loop order (the face interior is on the left of
  // the loop), side_a precedes it. Face-interior sources: source_point = -1
  // and both sides empty.
  int source_point = -1;
  std::vector<int> side_a, side_b;
  double radius = 0;      // R, chart units
  // Transition rows beyond R (LocalControl::transition_layers): the radii
  // of their outer fronts, increasing, each row at most beta times as thick
  // as the one before (at the control's law's spacing there); the zone
  // reaches the last. About a boundary source (triangle faces) the sides
  // carry the boundary's next nodes out to it.
  std::vector<double> transition_radii;
  double zone_radius() const { return transition_radii.empty() ? radius : transition_radii.back(); }
  int transition_rows() const { return static_cast<int>(transition_radii.size()); }
  double size = 0;        // s_l, chart units
  double end_size = 0;    // g(R) for a linear chamber size function; 0 = constant g = s_l
  ChamberShape shape = ChamberShape::kCircle;
  Vec2 direction = Vec2::UnitX();  // unit; orients the lattice of interior chambers
  TriangleShape triangle_shape = TriangleShape::kEquilateral;
  // The chamber's triangles pair into quads (a quad face): a square cell's
  // two halves are kept together or not at all.
  bool quad_cells = false;
  // An odd count of quad rings about a face point: the lattice's cells
  // (twice the quads) are centred on the source, whose 2 x 2 seed is the
  // split of the central cell; layer_count is then the ring count.
  bool centred_cells = false;
  LayerFunction layer_function = LayerFunction::kConstant;
  int layer_count = 0;              // 0 = as many as fit
  std::vector<double> layer_radii;  // kExplicit, chart units
};

// What the chamber asks of its layers (chamber_layers.h).
inline LayerRequest layer_request(const LocalChamber& c) {
  LayerRequest r;
  r.radius = c.radius;
  r.size = c.size;
  r.end_size = c.end_size;
  r.function = c.layer_function;
  r.count = c.layer_count;
  r.radii = c.layer_radii;
  return r;
}

// A node of a template: an existing face point, or a new chamber node.
struct TemplateNode {
  Vec2 point = Vec2::Zero();
  int domain_point = -1;  // >= 0: this node IS that face point (a boundary node)
  // A node on the boundary line beyond the zone, where the face has no node:
  // it only completes the pattern, and no triangle using it may be kept.
  bool forbidden = false;
};

struct TemplateTriangle {
  std::array<int, 3> nodes{};  // indices into ChamberTemplate::nodes, counter-clockwise
  int layer = 1;               // 1 = the first front advance
  // The other half of this triangle's quad cell (polar rings, square cells
  // of a chamber in a quad face), or -1: the
  // advance keeps both halves or neither, since a lone half would be split
  // into three poor quads.
  int partner = -1;
};

// The ideal layered mesh of one chamber, as far as the pattern reaches; the
// advance (grow_chambers.h) keeps the part inside the zone and clear of
// everything else.
struct ChamberTemplate {
  std::vector<TemplateNode> nodes;
  std::vector<TemplateTriangle> triangles;
  int center = -1;  // template node at the source (every first-layer triangle uses it)
  int layers = 0;   // largest layer index
  // An exact lattice (the triangle lattice about an interior source, any
  // square grid): every triangle is the pattern's ideal already, so
  // relax_chambers leaves it as laid.
  bool lattice = false;
  // #triangles when the template was laid in a chart of the chamber's own
  // (chamber_chart.h): whether each triangle lies in the zone, decided
  // there, where R is geodesic. Empty: the zone is tested in the face chart.
  std::vector<char> in_zone;
};

// The zone test (grow_chambers.h): the centroid of a triangle lies within R
// of the source (circle) or in the square of half-side R along `direction`.
bool in_chamber_zone(const LocalChamber& chamber, const Vec2& centroid);

// Every chamber of one face after the advance: triangles over face points
// (indices < domain_points) and new chamber nodes (indices >= domain_points).
struct ChamberMesh {
  int domain_points = 0;
  std::vector<Vec2> points;                  // #domain_points + new chamber nodes
  std::vector<std::array<int, 3>> triangles; // counter-clockwise
  std::vector<int> chamber_of;               // #triangles: index into the face's LocalChamber list
  std::vector<int> layer_of;                 // #triangles: layer index
  // #new nodes (points[domain_points + i]): the control whose face-interior
  // source this node is (its 3D position is then the source, exactly), else -1.
  std::vector<int> source_of_node;
};

}  // namespace bicameral
