// File: measure_fidelity.h
// Geometric fidelity of a face mesh to the input, and the distortion of the
// face's chart: how far the output leaves the input
// surface, how far the input lies from the output, and how much the map
// between chart and surface bends angles and areas.
#pragma once

#include <cstddef>
#include <vector>

#include "core/flatten/face_chart.h"
#include "core/mesh/cancel.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/surface.h"
#include "core/topology/topology.h"

namespace bicameral {

struct ChartFidelity {
  // Of the face's input triangles (length unit); the *_relative fields
  // below are shares of it.
  double bounding_box_diagonal = 0;
  // Largest distance from an output node to the face's input triangles:
  // rounding only on a plane; on a curved face the nodes lie on the smooth
  // surface the triangles sample (smooth_surface.h) and boundary nodes on
  // the curves their chords sample (curve_points), off the input by up to
  // its sag.
  double max_node_distance = 0;
  double max_node_distance_relative = 0;
  // Largest distance from an input node of the face to the output
  // elements: the chordal error of the flat output elements over the
  // curved input (about h²/8R across a curvature radius R at size h).
  double max_vertex_distance = 0;
  double max_vertex_distance_relative = 0;

  // The chart over the face's input triangles, each mapped by to_2d of its
  // three nodes; J is the 3D/2D Jacobian with singular values σ1 >= σ2.
  std::size_t triangles = 0;          // input triangles measured
  std::size_t flipped_triangles = 0;  // not counter-clockwise in the chart (exact orient2d)
  // Angle distortion σ1/σ2 (1: conformal; a chart circle becomes an ellipse
  // of this aspect ratio): largest, and mean weighted by surface area.
  double max_angle_distortion = 1;
  double mean_angle_distortion = 1;
  // Area distortion max(r, 1/r), r = (area3/area2) / (Σ area3 / Σ area2)
  // (1: the chart scales every triangle's area alike): largest and mean
  // weighted by surface area.
  double max_area_distortion = 1;
  double mean_area_distortion = 1;
};

// @param[in] surface  the input surface
// @param[in] face     the face (its input triangles)
// @param[in] mesh     the face's output mesh (triangles, or quads split in two)
// @param[in] chart    the chart the face was meshed in
// @return the statistics; zero distances for an empty mesh. O((n + m) log)
//         with a 3D grid over each triangle set. Polls `cancel` (may be
//         null): once it has fired the statistics are partial, and the
//         caller is to check the token.
ChartFidelity measure_fidelity(const Surface& surface, const TopoFace& face, const FaceMesh& mesh,
                               const FaceChart& chart, const CancelToken* cancel = nullptr);

// Some of a face's input triangles and the chart they were meshed in.
struct ChartPart {
  const FaceChart* chart = nullptr;
  const std::vector<int>* triangles = nullptr;  // indices into Surface::triangles
};

// The same figures for one output face meshed over several charts (a face
// cut into pieces, split at creases, or merged with a narrow neighbour).
// @param[in] face_triangles  the output face's input triangles (the diagonal's box)
// @param[in] reference       every input triangle the mesh was made over: output
//                            nodes are measured against these
// @param[in] measured_nodes  the input nodes measured against the mesh
// @param[in] charts          the face's triangles in each chart; distortion is
//                            summed over them (area ratios per chart)
ChartFidelity measure_fidelity(const Surface& surface, const std::vector<int>& face_triangles,
                               const std::vector<int>& reference, const std::vector<int>& measured_nodes,
                               const FaceMesh& mesh, const std::vector<ChartPart>& charts,
                               const CancelToken* cancel = nullptr);

}  // namespace bicameral
