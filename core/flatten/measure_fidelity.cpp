// File: measure_fidelity.cpp
// Two nearest-triangle sweeps (output nodes against the input, input nodes
// against the output) and one pass over the input triangles for the map.
#include "core/flatten/measure_fidelity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/flatten/triangle_grid3.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

// Singular values of a 2x2 matrix, largest first (closed form).
std::pair<double, double> singular_values(const Eigen::Matrix2d& m) {
  const double e = 0.5 * (m(0, 0) + m(1, 1)), f = 0.5 * (m(0, 0) - m(1, 1));
  const double g = 0.5 * (m(1, 0) + m(0, 1)), h = 0.5 * (m(1, 0) - m(0, 1));
  const double q = std::hypot(e, h), r = std::hypot(f, g);
  return {q + r, std::abs(q - r)};
}

// True once the token has fired, checked every 1024th item (cancel may be null).
bool stopped(const CancelToken* cancel, std::size_t i) {
  return cancel != nullptr && (i & 1023) == 0 && !cancel->check().ok();
}

// The input nodes of a set of triangles, sorted.
std::vector<int> nodes_of(const Surface& surface, const std::vector<int>& triangles) {
  std::vector<int> nodes;
  for (int t : triangles)
    for (int n : surface.triangles[t]) nodes.push_back(n);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

// Output nodes against the `reference` triangles, the `measured` input
// nodes against the output elements, the diagonal of the `box` nodes.
void measure_distances(const Surface& surface, const std::vector<int>& reference, const std::vector<int>& measured,
                       const std::vector<int>& box_nodes, const FaceMesh& mesh, ChartFidelity& out,
                       const CancelToken* cancel) {
  // The reference's own nodes, renumbered: the grid copies only those.
  const std::vector<int> input_nodes = nodes_of(surface, reference);
  std::vector<Vec3> points;
  for (int n : input_nodes) points.push_back(surface.nodes[n]);
  Eigen::AlignedBox3d box;
  for (int n : box_nodes) box.extend(surface.nodes[n]);
  std::vector<std::array<int, 3>> input;
  for (int t : reference) {
    std::array<int, 3> local;
    for (int k = 0; k < 3; ++k)
      local[k] = static_cast<int>(std::lower_bound(input_nodes.begin(), input_nodes.end(), surface.triangles[t][k]) -
                                  input_nodes.begin());
    input.push_back(local);
  }
  out.bounding_box_diagonal = input.empty() || box_nodes.empty() ? 0.0 : box.diagonal().norm();
  if (mesh.nodes.empty() || input.empty()) return;

  const TriangleGrid3 input_grid(std::move(points), std::move(input));
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (stopped(cancel, i)) return;
    out.max_node_distance = std::max(out.max_node_distance, input_grid.nearest(mesh.nodes[i]).distance);
  }

  std::vector<std::array<int, 3>> output;
  const int k = mesh.nodes_per_element();
  for (std::size_t e = 0; e < mesh.element_count(); ++e) {
    const int* v = &mesh.elements[e * static_cast<std::size_t>(k)];
    output.push_back({v[0], v[1], v[2]});
    if (k == 4) output.push_back({v[0], v[2], v[3]});
  }
  if (!output.empty()) {
    const TriangleGrid3 output_grid(mesh.nodes, std::move(output));
    for (std::size_t i = 0; i < measured.size(); ++i) {
      if (stopped(cancel, i)) return;
      out.max_vertex_distance =
          std::max(out.max_vertex_distance, output_grid.nearest(surface.nodes[measured[i]]).distance);
    }
  }
  if (out.bounding_box_diagonal > 0) {
    out.max_node_distance_relative = out.max_node_distance / out.bounding_box_diagonal;
    out.max_vertex_distance_relative = out.max_vertex_distance / out.bounding_box_diagonal;
  }
}

// Distortion of each chart over its triangles, in one sum: the area ratio
// of a triangle is taken against its own chart's overall ratio.
void measure_distortion(const Surface& surface, const std::vector<ChartPart>& parts, ChartFidelity& out,
                        const CancelToken* cancel) {
  struct Sample {
    double area3, area2, angle;
  };
  double angle_sum = 0, area_sum = 0, all3 = 0;
  out.max_angle_distortion = out.max_area_distortion = 1;
  for (const ChartPart& part : parts) {
    std::vector<Sample> samples;
    double total3 = 0, total2 = 0;
    for (int t : *part.triangles) {
      if (stopped(cancel, out.triangles)) return;
      const auto& tri = surface.triangles[t];
      const Vec3 &a = surface.nodes[tri[0]], &b = surface.nodes[tri[1]], &c = surface.nodes[tri[2]];
      const Vec2 qa = part.chart->to_2d(a), qb = part.chart->to_2d(b), qc = part.chart->to_2d(c);
      ++out.triangles;
      if (orient2d(qa, qb, qc) != Orientation::kPositive) {
        ++out.flipped_triangles;
        continue;
      }
      // J = P U⁻¹: P the triangle's edges in its own orthonormal frame, U in the chart.
      const Vec3 e1 = b - a, e2 = c - a;
      const Vec3 x = e1.normalized(), y = (e2 - e2.dot(x) * x).normalized();
      Eigen::Matrix2d p, u;
      p << e1.dot(x), e2.dot(x), e1.dot(y), e2.dot(y);
      u << (qb - qa).x(), (qc - qa).x(), (qb - qa).y(), (qc - qa).y();
      const auto [s1, s2] = singular_values(p * u.inverse());
      const double area3 = 0.5 * e1.cross(e2).norm(), area2 = 0.5 * u.determinant();
      samples.push_back({area3, area2, s2 > 0 ? s1 / s2 : std::numeric_limits<double>::infinity()});
      total3 += area3, total2 += area2;
    }
    if (samples.empty() || !(total2 > 0)) continue;
    for (const Sample& s : samples) {
      const double r = (s.area3 / s.area2) / (total3 / total2);
      const double area = std::max(r, 1 / r);
      out.max_angle_distortion = std::max(out.max_angle_distortion, s.angle);
      out.max_area_distortion = std::max(out.max_area_distortion, area);
      angle_sum += s.area3 * s.angle, area_sum += s.area3 * area;
    }
    all3 += total3;
  }
  if (!(all3 > 0)) return;
  out.mean_angle_distortion = angle_sum / all3;
  out.mean_area_distortion = area_sum / all3;
}

}  // namespace

ChartFidelity measure_fidelity(const Surface& surface, const TopoFace& face, const FaceMesh& mesh,
                               const FaceChart& chart, const CancelToken* cancel) {
  ChartFidelity out;
  const std::vector<int> nodes = nodes_of(surface, face.triangles);
  measure_distances(surface, face.triangles, nodes, nodes, mesh, out, cancel);
  measure_distortion(surface, {ChartPart{&chart, &face.triangles}}, out, cancel);
  return out;
}

ChartFidelity measure_fidelity(const Surface& surface, const std::vector<int>& face_triangles,
                               const std::vector<int>& reference, const std::vector<int>& measured_nodes,
                               const FaceMesh& mesh, const std::vector<ChartPart>& charts,
                               const CancelToken* cancel) {
  ChartFidelity out;
  measure_distances(surface, reference, measured_nodes, nodes_of(surface, face_triangles), mesh, out, cancel);
  measure_distortion(surface, charts, out, cancel);
  return out;
}

}  // namespace bicameral
