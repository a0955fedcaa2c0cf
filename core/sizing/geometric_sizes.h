// File: geometric_sizes.h
// Geometry-aware sizing underneath the bicameral controls: the size the
// shape of the part asks for at each input node, graded out at the H-shock
// bound so that it refines only where the geometry needs it.
//
// * Curvature: on faces, 2·rho·sin(pi/N) with rho the smallest radius of
//   curvature at the node, estimated per face (a crease or a face boundary
//   is no curvature); on CAD edges, the same of the curve's radius (the
//   circle through a node and its two neighbours; a turn above the feature
//   angle is a kink, not curvature). N = curvature_segments per full circle.
// * Proximity: on a face narrower than the size, its local width: the
//   distance from a boundary node across the face to the face's boundary
//   opposite (within 45 degrees of the inward normal there), so that a thin
//   strip or the tip of a sharp wedge gets elements that fit across it.
// * The sizes are clamped to [min_size, s_g] (min_size 0: s_g / 1000, so a
//   noisy node cannot ask for unbounded work) and graded over the input
//   tessellation, h_j <= h_i + ln(beta)·|p_i - p_j| (Dijkstra from the
//   finest), the same gradient as the residual H-shock field they feed.
#pragma once

#include <cmath>
#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/cancel.h"
#include "core/mesh/surface.h"
#include "core/topology/topology.h"

namespace bicameral {

struct GeometricSizeOptions {
  int curvature_segments = 16;  // 0: no curvature sizing
  double min_size = 0;          // floor; 0 = s_g / 1000
  double global_size = 1;       // s_g, the cap
  double beta = 1.4;            // H-shock bound of the grading
  double feature_angle_deg = 30;
};

// A convex face corner sharper than kSharpCornerDeg. A wedge is r·2 sin(a/2)
// wide at r from its tip, so elements fit across it only if its sides are
// graded towards the tip: the size there is slope·r down to r = tip_size,
// and the last tip_size is one segment, so that only the tip's own element
// carries the corner's angle (proximity alone sizes the sides by their width
// but the tip by its neighbours: one long sliver band and a few thin ones).
struct SharpCorner {
  int node = -1;        // the tip, an input node
  int face = -1;        // index into Topology::faces
  double angle = 0;     // the face's angle there, radians
  double slope = 0;     // min(2 sin(angle / 2), ln beta): across the wedge, or the H-shock gradient
  double tip_size = 0;  // the graded geometric size at the tip, at least the floor

  // The size the corner asks for at distance r from its tip.
  double size_at(double r) const { return r < tip_size ? tip_size : slope * r; }
};

inline constexpr double kSharpCornerDeg = 30.0;

// The finest size the corners ask for at p (infinity for none).
double corner_size_at(const std::vector<SharpCorner>& corners, const Surface& surface, const Vec3& p);

// The corners of one face (an index into Topology::faces), from corners
// sorted by face (GeometricSizes::corners).
std::vector<SharpCorner> face_corners(const std::vector<SharpCorner>& corners, int face);

struct GeometricSizes {
  // #Surface::nodes graded size at every input node (s_g where the geometry
  // asks for nothing finer, and on nodes no triangle uses).
  std::vector<double> node_size;
  // The sharp corners of the faces, by face then node (node_size does not
  // follow their sides' grading: it is linear between input nodes).
  std::vector<SharpCorner> corners;
  // Some node is finer than s_g, or some corner is sharp.
  bool active = false;
};

// @return the sizes; InvalidArgument for options out of range; the cancel
//         token's status.
absl::StatusOr<GeometricSizes> geometric_sizes(const Surface& surface, const Topology& topology,
                                               const GeometricSizeOptions& options,
                                               const CancelToken* cancel = nullptr);

// The size of a curvature of radius rho at N segments per circle.
inline double curvature_size(double rho, int segments) { return 2 * rho * std::sin(M_PI / segments); }

}  // namespace bicameral
