// File: input_features.h
// What a mesh of an input surface must keep, found from the input
// tessellation alone (not from the mesher's topology, so that a measurement
// does not trust the code it measures): its edges, the feature curves (open
// boundary, curves between two face ids, creases where the dihedral angle
// inside a face exceeds the feature angle), the corners of those curves and
// their radius of curvature.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/geom/vec.h"
#include "core/mesh/surface.h"

namespace bicameral::bench {

enum class EdgeKind : std::uint8_t {
  kInterior,      // two triangles of one face, dihedral within the feature angle
  kOpen,          // one triangle: the surface ends here
  kFaceBoundary,  // two triangles of different face ids
  kCrease,        // two triangles of one face id, dihedral above the feature angle
  kNonManifold,   // three or more triangles
};

struct InputEdge {
  int a = -1, b = -1;          // node indices, a < b
  std::vector<int> triangles;  // every triangle that has this edge
  EdgeKind kind = EdgeKind::kInterior;
  double dihedral_deg = 0;     // between the two triangles' normals (0: flat); 0 unless two triangles
  bool feature() const { return kind != EdgeKind::kInterior; }
};

inline constexpr double kSharpCornerDeg = 45.0;

struct InputFeatures {
  double diagonal = 0;  // of the input's bounding box
  std::vector<InputEdge> edges;
  std::vector<std::array<int, 3>> triangle_edges;  // edge index of corner k -> k+1 of each triangle
  std::vector<Vec3> triangle_normals;              // unit, as the triangle is oriented
  std::vector<std::vector<int>> node_edges;        // every edge at each node
  std::vector<std::vector<int>> node_features;     // the feature edges at each node
  // A feature node where not exactly two feature edges meet, or where the
  // curve through it turns by more than the feature angle: the mesh must
  // have a node there.
  std::vector<char> corner;
  // Radius of curvature of the feature curve at each feature node: the
  // circle through it and its two neighbours on the curve; +inf where the
  // three are collinear, at corners and off the curves.
  std::vector<double> node_radius;
  // The smallest corner angle of the input: at each corner, the angle sum
  // of each fan of triangles between two feature edges. 180 without corners.
  double smallest_corner_deg = 180;
  // Corners with a fan under kSharpCornerDeg: an element there carries the
  // corner's angle whatever the mesher does (issue 21 counts its targets
  // without them).
  std::vector<Vec3> sharp_corners;
  std::size_t count(EdgeKind kind) const;
  // Radius of curvature along feature edge e: the smaller of its ends' radii
  // (a corner end contributes nothing; +inf when both are corners).
  double edge_radius(int e) const;
  std::vector<int> feature_edges() const;
};

InputFeatures find_input_features(const Surface& surface, double feature_angle_deg);

}  // namespace bicameral::bench
