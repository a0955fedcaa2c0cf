// File: mesh_fidelity.cpp
// See mesh_fidelity.h. Quality, orientation, conformity and size here; the
// distances in mesh_deviation.cpp.
#include "tests/bench/measure/mesh_fidelity.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/quality/quad_metrics.h"
#include "core/quality/triangle_metrics.h"
#include "tests/bench/measure/mesh_deviation.h"
#include "tests/bench/measure/segment_grid.h"

namespace bicameral::bench {
namespace {

Distribution distribution(std::vector<double> v) {
  Distribution d;
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.01 * static_cast<double>(v.size())));
  d.count = v.size();
  d.min = v.front(), d.max = v.back(), d.mean = sum / static_cast<double>(v.size());
  d.p1 = v[std::max<std::size_t>(rank, 1) - 1];
  return d;
}

// Orientation against the input (by entity) and element quality.
void measure_quality(const MeshFile& mesh, const TriangleGrid3& input_grid, const InputFeatures& f, Fidelity& out) {
  std::vector<Vec3> reference(mesh.elements.size());
  std::map<int, std::pair<std::size_t, std::size_t>> votes;  // entity -> (agree, against)
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const MeshFile::Element& e = mesh.elements[i];
    const TriangleGrid3::Hit hit = input_grid.nearest(centroid(mesh, e));
    reference[i] = hit.triangle >= 0 ? f.triangle_normals[hit.triangle] : Vec3::Zero();
    const double d = vector_area(mesh, e).dot(reference[i]);
    auto& [agree, against] = votes[e.entity];
    agree += d > 0, against += d < 0;
  }
  std::map<int, bool> flipped;
  for (const auto& [entity, v] : votes) {
    flipped[entity] = v.second > v.first;
    out.flipped_entities += flipped[entity];
  }
  out.entities = votes.size();
  std::vector<double> angles, jacobians, angles_off, jacobians_off;
  const double tolerance = 1e-9 * f.diagonal;
  const auto at_sharp_corner = [&](const MeshFile::Element& e) {
    for (int k = 0; k < e.corners; ++k)
      for (const Vec3& c : f.sharp_corners)
        if ((mesh.nodes[e.nodes[k]] - c).norm() <= tolerance) return true;
    return false;
  };
  double worst = INFINITY;
  auto note = [&](const MeshFile::Element& e, double quality, bool inverted) {
    if (quality < worst) worst = quality, out.worst_element = centroid(mesh, e);
    if (inverted && out.inverted == 1) out.inverted_element = centroid(mesh, e);
  };
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const MeshFile::Element& e = mesh.elements[i];
    const Vec3 n = flipped[e.entity] ? Vec3(-reference[i]) : reference[i];
    const auto& p = mesh.nodes;
    if (e.corners == 3) {
      ++out.triangles;
      const TriangleMetrics m = triangle_metrics(p[e.nodes[0]], p[e.nodes[1]], p[e.nodes[2]], n);
      if (m.degenerate) {
        ++out.degenerate;
        continue;
      }
      out.inverted += m.inverted;
      angles.push_back(m.min_angle_deg);
      if (!at_sharp_corner(e)) angles_off.push_back(m.min_angle_deg);
      note(e, m.min_angle_deg, m.inverted);
    } else {
      ++out.quads;
      const QuadMetrics m = quad_metrics({p[e.nodes[0]], p[e.nodes[1]], p[e.nodes[2]], p[e.nodes[3]]}, n);
      if (m.degenerate) {
        ++out.degenerate;
        continue;
      }
      out.inverted += m.inverted;
      jacobians.push_back(m.scaled_jacobian);
      if (!at_sharp_corner(e)) jacobians_off.push_back(m.scaled_jacobian);
      note(e, m.scaled_jacobian, m.inverted);
    }
  }
  out.min_angle_deg = distribution(std::move(angles));
  out.scaled_jacobian = distribution(std::move(jacobians));
  out.min_angle_off_sharp = distribution(std::move(angles_off));
  out.scaled_jacobian_off_sharp = distribution(std::move(jacobians_off));
}

// Edges of one element must end on the input's open boundary: anywhere
// else they are a seam where two sides' nodes differ, or a hole.
void measure_conformity(const Surface& input, const InputFeatures& f, const MeshFile& mesh,
                        const std::vector<MeshEdge>& edges, Fidelity& out) {
  std::vector<Segment> open;
  std::vector<double> open_length;
  for (const InputEdge& e : f.edges)
    if (e.kind == EdgeKind::kOpen) {
      open.push_back({input.nodes[e.a], input.nodes[e.b]});
      open_length.push_back((input.nodes[e.a] - input.nodes[e.b]).norm());
    }
  const SegmentGrid open_grid(std::move(open));
  for (const MeshEdge& e : edges) {
    if (e.elements.size() > 2) ++out.nonmanifold_edges;
    if (e.elements.size() != 1) continue;
    ++out.free_edges;
    // Both ends on the open boundary (how far the edge itself strays from it
    // is the boundary deviation's business). Gmsh, and ours, put nodes on the
    // curve the input's chords sample, off a chord by up to its sag: at most
    // 0.066 of the chord where the curve turns by under 30 degrees per input
    // vertex (the feature angle). Allow that, and a tenth of the edge.
    const Vec3 a = mesh.nodes[e.a], b = mesh.nodes[e.b];
    for (const Vec3& p : {a, b}) {
      const SegmentGrid::Hit hit = open_grid.nearest(p);
      const double allowed =
          0.1 * (b - a).norm() + 1e-6 * f.diagonal + (hit.segment < 0 ? 0.0 : 0.07 * open_length[hit.segment]);
      if (hit.segment < 0 || hit.distance > allowed) {
        ++out.nonconforming_edges;
        break;
      }
    }
  }
}

double reference_at(const Surface& s, const TriangleGrid3& grid, const ReferenceSizes& r, const Vec3& p) {
  const TriangleGrid3::Hit hit = grid.nearest(p);
  if (hit.triangle < 0) return NAN;
  const auto& t = s.triangles[hit.triangle];
  const Vec3& w = hit.closest.barycentric;
  return w[0] * r.graded[t[0]] + w[1] * r.graded[t[1]] + w[2] * r.graded[t[2]];
}

void measure_size(const Surface& input, const TriangleGrid3& grid, const ReferenceSizes& r, const MeshFile& mesh,
                  const std::vector<MeshEdge>& edges, const FidelityOptions& o, Fidelity& out) {
  const double rate = std::log(o.beta);
  double ratio_sum = 0;
  for (const MeshEdge& e : edges) {
    const Vec3 a = mesh.nodes[e.a], b = mesh.nodes[e.b], mid = 0.5 * (a + b);
    // A control's law ends within 3 R (stage II) plus the H-shock run from
    // there to s_g: its neighbourhood is not far field.
    bool near_control = false;
    for (const auto& c : o.controls)
      near_control |= (mid - c.location).norm() <= 3 * c.radius + std::abs(o.global_size - c.local_size) / rate;
    if (near_control) continue;
    const double target = reference_at(input, grid, r, mid);
    if (!(target > 0) || !std::isfinite(target)) continue;
    const double ratio = (b - a).norm() / target;
    ++out.far_edges;
    out.far_conforming += ratio >= 1 / std::sqrt(2.0) && ratio <= std::sqrt(2.0);
    ratio_sum += ratio;
  }
  out.far_mean_ratio = out.far_edges ? ratio_sum / static_cast<double>(out.far_edges) : 0;
}

nlohmann::json json_of(const Distribution& d) {
  if (d.count == 0) return nullptr;
  return {{"count", d.count}, {"min", d.min}, {"p1", d.p1}, {"mean", d.mean}, {"max", d.max}};
}

nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json json_of(const Deviation& d) {
  return {{"samples", d.samples},
          {"violations", d.violations},
          {"max_ratio", finite_or_null(d.max_ratio)},
          {"max_distance", finite_or_null(d.max_distance)},
          {"worst", {d.worst.x(), d.worst.y(), d.worst.z()}}};
}

}  // namespace

Fidelity measure_fidelity(const Surface& input, const InputFeatures& features, const ReferenceSizes& reference,
                          const MeshFile& mesh, const FidelityOptions& options) {
  Fidelity out;
  out.diagonal = features.diagonal;
  out.nodes = mesh.nodes.size();
  out.elements = mesh.elements.size();
  const TriangleGrid3 input_grid(input.nodes, input.triangles);
  const std::vector<MeshEdge> edges = mesh_edges(mesh);
  measure_quality(mesh, input_grid, features, out);
  measure_conformity(input, features, mesh, edges, out);
  measure_corners(input, features, mesh, edges, out);
  measure_boundary(input, features, mesh, edges, mesh_curves(mesh, edges, options.feature_angle_deg), options, out);
  measure_surface(input, input_grid, mesh, edges, out);
  measure_size(input, input_grid, reference, mesh, edges, options, out);
  return out;
}

nlohmann::json to_json(const Fidelity& f) {
  const double diag = f.diagonal > 0 ? f.diagonal : 1;
  return {
      {"nodes", f.nodes},
      {"elements", f.elements},
      {"triangles", f.triangles},
      {"quads", f.quads},
      {"entities", f.entities},
      {"degenerate", f.degenerate},
      {"inverted", f.inverted},
      {"flipped_entities", f.flipped_entities},
      {"worst_element", {f.worst_element.x(), f.worst_element.y(), f.worst_element.z()}},
      {"inverted_element", {f.inverted_element.x(), f.inverted_element.y(), f.inverted_element.z()}},
      {"min_angle", json_of(f.min_angle_deg)},
      {"scaled_jacobian", json_of(f.scaled_jacobian)},
      {"min_angle_off_sharp_corners", json_of(f.min_angle_off_sharp)},
      {"scaled_jacobian_off_sharp_corners", json_of(f.scaled_jacobian_off_sharp)},
      {"free_edges", f.free_edges},
      {"nonconforming_edges", f.nonconforming_edges},
      {"nonmanifold_edges", f.nonmanifold_edges},
      {"corners", f.corners},
      {"missing_corners", f.missing_corners},
      {"worst_corner_distance", finite_or_null(f.worst_corner_distance)},
      {"worst_corner", {f.worst_corner.x(), f.worst_corner.y(), f.worst_corner.z()}},
      {"boundary_mesh_to_input", json_of(f.boundary_mesh_to_input)},
      {"boundary_input_to_mesh", json_of(f.boundary_input_to_mesh)},
      {"surface_mesh_to_input", finite_or_null(f.surface_mesh_to_input / diag)},
      {"surface_input_to_mesh", finite_or_null(f.surface_input_to_mesh / diag)},
      {"diagonal", f.diagonal},
      {"far_field", {{"edges", f.far_edges}, {"share", f.far_share()}, {"mean_ratio", f.far_mean_ratio}}},
  };
}

}  // namespace bicameral::bench
