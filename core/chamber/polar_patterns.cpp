// File: polar_patterns.cpp
// The polar rings pattern of template_patterns.h, for graded quad chambers.
//
// Layers whose thickness grows about as fast as their radius (Fibonacci:
// t_k / r_k = 1, 1, 0.75, 0.71, 0.67) keep one cell count per ring, so a
// ring of kPolarQuadSectors trapezoids per layer stays near-square out to R
// where square layers or a triangle lattice would need a seam per layer.
// Every cell is two triangles of one layer; the quad face pairs them into a
// quad and splits that into 2 x 2 quads (two rows per layer, the lattice at
// twice the size as for even chambers), scaled Jacobian cos(π / 8) = 0.924.
//
// The core (layer 1) is four kites (S, F_2i, F_2i+1, F_2i+2). A quad mesh of
// a disk has four nodes of valence 3 somewhere (Euler); here they are the
// kite tips F_2i+1, each the corner of one quad that cannot reach 0.9
// (three corners share 360°). The tips stand kKiteTipRadius × r_1 out, so
// that the kite (scaled Jacobian 0.77) outscores the pairing of two
// neighbouring kites' halves (0.64) and the pairing keeps the kites.
#include <array>
#include <cmath>

#include "core/chamber/template_patterns.h"

namespace bicameral {
namespace {

constexpr double kKiteTipRadius = 1.037;

int add_node(const Vec2& p, ChamberTemplate& out) {
  TemplateNode n;
  n.point = p;
  out.nodes.push_back(n);
  return static_cast<int>(out.nodes.size()) - 1;
}

}  // namespace

absl::StatusOr<ChamberTemplate> polar_rings_pattern(const ChamberRays& rays, int fronts) {
  const int m = rays.sectors();
  if (!rays.closed() || m % 2 != 0 || fronts < 1)
    return absl::InvalidArgumentError("polar rings need an interior chamber, an even sector count and a front");
  if (static_cast<std::size_t>(2 * m) * fronts > kMaxTemplateTriangles)
    return absl::ResourceExhaustedError("a polar chamber template would have too many triangles");
  ChamberTemplate out;
  TemplateNode center;
  center.point = rays.source();
  out.nodes.push_back(center);
  out.center = 0;
  std::vector<int> lower(m);
  for (int j = 0; j < m; ++j) {
    const Vec2 p = rays.point(j, 1);
    lower[j] = add_node(j % 2 ? Vec2(rays.source() + kKiteTipRadius * (p - rays.source())) : p, out);
  }
  // The two halves of one cell, partners of each other.
  auto add_cell = [&](std::array<int, 3> first, std::array<int, 3> second, int layer) {
    const int t = static_cast<int>(out.triangles.size());
    out.triangles.push_back({first, layer, t + 1});
    out.triangles.push_back({second, layer, t});
  };
  for (int i = 0; i < m; i += 2) {
    const int a = lower[i], tip = lower[i + 1], b = lower[(i + 2) % m];
    add_cell({0, a, tip}, {0, tip, b}, 1);
  }
  for (int k = 2; k <= fronts; ++k) {
    std::vector<int> upper(m);
    for (int j = 0; j < m; ++j) upper[j] = add_node(rays.point(j, k), out);
    for (int j = 0; j < m; ++j) {
      const int a0 = lower[j], a1 = lower[(j + 1) % m], b0 = upper[j], b1 = upper[(j + 1) % m];
      add_cell({a0, b0, b1}, {a0, b1, a1}, k);
    }
    lower = std::move(upper);
  }
  out.layers = fronts;
  out.lattice = true;  // laid as designed: relax_chambers leaves it
  return out;
}

}  // namespace bicameral
