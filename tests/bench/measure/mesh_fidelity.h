// File: mesh_fidelity.h
// How well a mesh (ours or Gmsh's, read from MSH) answers its input, in the
// terms of issue 20's targets, measured against the input tessellation
// alone:
//   * conformity: mesh edges used by one element that do not lie on the
//     input's open boundary (two faces whose shared nodes differ leave such
//     edges on both sides), and edges of three or more elements;
//   * orientation: an element is inverted when its normal points against
//     the input's under it (an entity whose elements mostly do is counted as
//     flipped as a whole instead: the other side's convention);
//   * corners: every input corner (input_features.h) must be a mesh node;
//   * boundary deviation, both ways: points of the mesh's boundary curves
//     (edges of one element or between two entities) to the input's feature
//     curves, and points of the input's feature curves to the mesh's
//     (boundary curves and creases), each over a tolerance: 2 % of the input
//     curve's radius of curvature, or the input chord's own sag where
//     that is larger (the input is known no better: a mesh on the CAD curve
//     is that far off the chord), or 1 % of s_g where the curve is straight
//     (radius above 50 s_g, where a chord of length s_g sags by less than
//     s_g/400); the largest such tolerance of the input segments within half
//     a mesh edge of the point, so that a chord across the joint of a straight
//     run and an arc is judged by the arc;
//   * surface deviation, both ways: mesh nodes, edge midpoints and element
//     centroids to the input triangles; input nodes and triangle centroids
//     to the mesh (a quad as four triangles about its centroid);
//   * quality: per-triangle smallest angle, per-quad scaled Jacobian
//     (core/quality's metrics), over all elements and over those away from
//     the input's sharp corners;
//   * size: share of mesh edges whose length over the reference size
//     (reference_size.h) at the midpoint lies in [1/sqrt 2, sqrt 2], over
//     the far field (edges farther from every local control than its reach).
#pragma once

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/geom/vec.h"
#include "core/mesh/surface.h"
#include "tests/bench/measure/input_features.h"
#include "tests/bench/measure/mesh_file.h"
#include "tests/bench/measure/reference_size.h"

namespace bicameral::bench {

struct FidelityOptions {
  double global_size = 0;
  double beta = 1.4;
  double feature_angle_deg = 30;
  double curve_tolerance = 0.02;     // of the radius of curvature
  double straight_tolerance = 0.01;  // of s_g
  double straight_radius = 50;       // in s_g: above it a curve counts as straight
  struct Control {
    Vec3 location = Vec3::Zero();
    double local_size = 0, radius = 0;
  };
  std::vector<Control> controls;  // their neighbourhoods are not far field
};

struct Distribution {
  std::size_t count = 0;
  double min = 0, p1 = 0, mean = 0, max = 0;  // p1: 1st percentile by nearest rank
};

struct Deviation {
  std::size_t samples = 0;
  std::size_t violations = 0;  // samples above their tolerance
  double max_ratio = 0;        // largest distance / tolerance
  double max_distance = 0;
  Vec3 worst = Vec3::Zero();   // the sample of max_ratio
};

struct Fidelity {
  std::size_t nodes = 0, elements = 0, triangles = 0, quads = 0, entities = 0;
  std::size_t degenerate = 0, inverted = 0, flipped_entities = 0;
  Distribution min_angle_deg, scaled_jacobian;
  // The same over the elements with no node at a sharp input corner
  // (InputFeatures::sharp_corners).
  Distribution min_angle_off_sharp, scaled_jacobian_off_sharp;
  Vec3 worst_element = Vec3::Zero();     // centroid of the element of the smallest angle or SJ
  Vec3 inverted_element = Vec3::Zero();  // centroid of an inverted element, if any
  std::size_t free_edges = 0, nonconforming_edges = 0, nonmanifold_edges = 0;
  std::size_t corners = 0, missing_corners = 0;
  double worst_corner_distance = 0;
  Vec3 worst_corner = Vec3::Zero();
  Deviation boundary_mesh_to_input, boundary_input_to_mesh;
  double surface_mesh_to_input = 0, surface_input_to_mesh = 0;  // largest distances
  double diagonal = 0;                                         // of the input
  std::size_t far_edges = 0, far_conforming = 0;
  double far_mean_ratio = 0;
  double far_share() const { return far_edges ? static_cast<double>(far_conforming) / far_edges : 0; }
};

Fidelity measure_fidelity(const Surface& input, const InputFeatures& features, const ReferenceSizes& reference,
                          const MeshFile& mesh, const FidelityOptions& options);

nlohmann::json to_json(const Fidelity& f);

}  // namespace bicameral::bench
