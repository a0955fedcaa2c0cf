// File: polar_patterns.cpp
// The polar rings pattern of template_patterns.h, for graded quad chambers.
//
// Layers whose thickness grows about as fast as their radius (Fibonacci:
// t_k / r_k = 1, 1, 0.75, 0.71, 0.67) keep one cell count per ring, so a
// ring of polar_cells_per_turn trapezoids per layer stays near-square out to R
// where square layers or a triangle lattice would need a seam per layer.
// Every cell is two triangles of one layer; the quad face pairs them into a
// quad and splits that into 2 x 2 quads (two rows per layer, the lattice at
// twice the size as for even chambers), scaled Jacobian cos(π / 12) = 0.966
// in a full ring of 12.
//
// The core (layer 1) is kites (S, F_2i, F_2i+1, F_2i+2), six in a full
// ring. A quad mesh of a disk has a valence excess of four (Euler): here
// the six kite tips F_2i+1 of valence 3 and the source of valence 6; each
// tip is the corner of one quad that cannot reach 0.9 (three corners share
// 360°). The tips stand a little past r_1 (kite_tip_radius), so that the
// kite outscores the pairing of two neighbouring kites' halves and the
// pairing keeps the kites.
#include <algorithm>
#include <array>
#include <cmath>

#include "core/chamber/template_patterns.h"

namespace bicameral {
namespace {

// How far out a kite's tip stands, in r_1, for a kite of `angle` at the
// source: 1.037 for the 90-degree kites of a corner's two cells, 1.1 for
// the 60-degree kites of a full ring of 12 (measured: the face's quads
// then keep SJ >= 0.77 and corners <= 129 degrees; 1.037 there gave 0.65
// and 139), in between linearly.
double kite_tip_radius(double angle) {
  const double t = std::clamp((M_PI / 2 - angle) / (M_PI / 6), 0.0, 1.0);
  return 1.037 + t * (1.1 - 1.037);
}

int add_node(const Vec2& p, ChamberTemplate& out) {
  TemplateNode n;
  n.point = p;
  out.nodes.push_back(n);
  return static_cast<int>(out.nodes.size()) - 1;
}

}  // namespace

absl::StatusOr<ChamberTemplate> polar_rings_pattern(const ChamberRays& rays, int fronts) {
  const int m = rays.sectors();
  if (m % 2 != 0 || fronts < 1)
    return absl::InvalidArgumentError("polar rings need an even sector count and a front");
  if (static_cast<std::size_t>(2 * m) * fronts > kMaxTemplateTriangles)
    return absl::ResourceExhaustedError("a polar chamber template would have too many triangles");
  // A closed chamber's ray m is ray 0; an edge-based one's rays 0 and m are
  // its sides, whose nodes (the boundary's, on the layer radii) stay put.
  const int rays_count = rays.closed() ? m : m + 1;
  const double tip = kite_tip_radius(2 * rays.opening() / m);
  ChamberTemplate out;
  TemplateNode center;
  center.point = rays.source();
  center.domain_point = rays.center_point();
  out.nodes.push_back(center);
  out.center = 0;
  auto ray_node = [&](int j, int k) {
    const bool side = !rays.closed() && (j == 0 || j == m);
    if (side) return add_ray_node(rays, j, k, out);
    const Vec2 p = rays.point(j, k);
    return add_node(k == 1 && j % 2 ? Vec2(rays.source() + tip * (p - rays.source())) : p, out);
  };
  std::vector<int> lower(rays_count);
  for (int j = 0; j < rays_count; ++j) lower[j] = ray_node(j, 1);
  auto at = [&](const std::vector<int>& ring, int j) { return ring[rays.closed() ? j % m : j]; };
  // The two halves of one cell, partners of each other.
  auto add_cell = [&](std::array<int, 3> first, std::array<int, 3> second, int layer) {
    const int t = static_cast<int>(out.triangles.size());
    out.triangles.push_back({first, layer, t + 1});
    out.triangles.push_back({second, layer, t});
  };
  for (int i = 0; i < m; i += 2) add_cell({0, at(lower, i), at(lower, i + 1)}, {0, at(lower, i + 1), at(lower, i + 2)}, 1);
  for (int k = 2; k <= fronts; ++k) {
    std::vector<int> upper(rays_count);
    for (int j = 0; j < rays_count; ++j) upper[j] = ray_node(j, k);
    for (int j = 0; j < m; ++j) {
      const int a0 = at(lower, j), a1 = at(lower, j + 1), b0 = at(upper, j), b1 = at(upper, j + 1);
      add_cell({a0, b0, b1}, {a0, b1, a1}, k);
    }
    lower = std::move(upper);
  }
  out.layers = fronts;
  out.lattice = true;  // laid as designed: relax_chambers leaves it
  return out;
}

}  // namespace bicameral
