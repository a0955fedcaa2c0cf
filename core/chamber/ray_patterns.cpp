// File: ray_patterns.cpp
// The staggered rays pattern of template_patterns.h, for layers too thick
// for one row each about a boundary source (Fibonacci at a corner or an
// edge point).
//
// Staggered circles (polar_rows_pattern, about a face point) meet a radial
// boundary across their rows, which cuts their triangles in half (30°).
// Here the lattice is turned a quarter: its rows are rays, so a radial
// boundary is one of them. Between an even ray (nodes on the fronts F_k,
// which are the boundary's nodes on the sides) and an odd ray (a node at
// the geometric mean of two fronts), the strip is a zigzag of triangles
// similar to each other; with rays 15° apart and fronts of ratio 1.27-1.40
// their angles stay >= 50°. Inside r_1 the core is kStaggeredCoreFronts
// evenly spaced fronts: a fan at the source, a strip zipped by angle to the
// first even front. The first odd nodes past the core stand a little
// farther out (kSeamShare of the first step), which keeps the triangle
// over each core segment near equilateral.
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/chamber/template_patterns.h"

namespace bicameral {
namespace {

// Where the first odd node stands between the core's last front and the
// next, as a share of the step in log radius (0.5 elsewhere).
constexpr double kSeamShare = 0.63;

// Below this opening the fan at the source is one triangle: at a corner of
// alpha < 100 degrees two triangles of alpha / 2 are both under 50 degrees,
// one triangle has base angles (180 - alpha) / 2, so only that one can be
// (a 90-degree corner: one 45-45-90 triangle instead of two of 45-67.5-67.5).
constexpr double kSingleTipOpening = 100 * M_PI / 180;

int add_free_node(const Vec2& p, ChamberTemplate& out) {
  TemplateNode n;
  n.point = p;
  out.nodes.push_back(n);
  return static_cast<int>(out.nodes.size()) - 1;
}

// The node of odd ray r between fronts k and k + 1.
Vec2 odd_point(const ChamberRays& rays, int r, int k, double share) {
  const Vec2 S = rays.source();
  const Vec2 a = rays.point(r, k) - S, b = rays.point(r, k + 1) - S;
  const double radius = std::pow(a.norm(), 1 - share) * std::pow(b.norm(), share);
  return S + radius * a.normalized();
}

void add_triangle(ChamberTemplate& out, int a, int b, int c, int layer) {
  out.triangles.push_back({{a, b, c}, layer, -1});
}

}  // namespace

absl::StatusOr<ChamberTemplate> staggered_rays_pattern(const LocalChamber& c, const std::vector<Vec2>& points) {
  if (c.source_point < 0 || c.side_a.empty() || c.side_b.empty())
    return absl::InvalidArgumentError("staggered rays need boundary nodes on both sides of the source");
  const double opening = ChamberRays(c, points, 1).opening();
  const int rays_count = 2 * std::max(1, static_cast<int>(std::lround(opening / (2 * kStaggeredRayDeg * M_PI / 180))));
  const ChamberRays rays(c, points, rays_count);
  const int core = kStaggeredCoreFronts;
  const int fronts = std::max(core + 1, rays.fronts_to_cover(c.zone_radius()));
  if (static_cast<std::size_t>(4 * rays_count) * fronts > kMaxTemplateTriangles)
    return absl::ResourceExhaustedError(
        absl::StrFormat("a chamber template would have more than %d triangles", kMaxTemplateTriangles));
  ChamberTemplate out;
  TemplateNode center;
  center.point = rays.source();
  center.domain_point = rays.center_point();
  out.nodes.push_back(center);
  out.center = 0;

  // Core: front k (k < core) of about rays_count·k / (2·core) segments,
  // evenly round; front `core` on the even rays.
  std::vector<int> lower{0};
  std::vector<double> lower_u{0.5};
  for (int k = 1; k <= core; ++k) {
    std::vector<int> upper;
    std::vector<double> upper_u;
    int n = k == core ? rays_count / 2 : std::max(1, static_cast<int>(std::lround(0.5 * rays_count * k / core)));
    if (k == 1 && opening < kSingleTipOpening) n = 1;
    for (int i = 0; i <= n; ++i) {
      const double u = static_cast<double>(i) / n;
      const bool end = i == 0 || i == n;
      upper.push_back(end ? add_ray_node(rays, i == 0 ? 0 : rays_count, k, out)
                          : (k == core ? add_ray_node(rays, 2 * i, k, out) : add_free_node(rays.point_at(u, k), out)));
      upper_u.push_back(u);
    }
    if (k == 1) {
      for (int i = 0; i < n; ++i) add_triangle(out, 0, upper[i], upper[i + 1], 1);
    } else {
      // Zip by angle: take the chain whose next node comes first. A front of
      // one segment would fan out of its first node that way; it takes the
      // triangle with the larger smallest angle instead.
      std::size_t i = 0, j = 0;
      const auto at = [&](int node) { return out.nodes[node].point; };
      while (i + 1 < lower.size() || j + 1 < upper.size()) {
        bool up = i + 1 >= lower.size();
        if (!up && j + 1 < upper.size())
          up = lower.size() == 2 ? min_angle_deg(at(lower[i]), at(upper[j]), at(upper[j + 1])) >=
                                       min_angle_deg(at(lower[i]), at(upper[j]), at(lower[i + 1]))
                                 : upper_u[j + 1] <= lower_u[i + 1];
        if (up) {
          add_triangle(out, lower[i], upper[j], upper[j + 1], k);
          ++j;
        } else {
          add_triangle(out, lower[i], upper[j], lower[i + 1], k);
          ++i;
        }
      }
    }
    lower = std::move(upper);
    lower_u = std::move(upper_u);
  }

  // Zigzag strips from front `core` outward.
  std::vector<int> even_k = lower;  // even ray 2i on front k
  std::vector<int> odd_k;           // odd ray 2i + 1 between fronts k and k + 1
  for (int i = 0; i < rays_count / 2; ++i)
    odd_k.push_back(add_free_node(odd_point(rays, 2 * i + 1, core, kSeamShare), out));
  for (int k = core; k < fronts; ++k) {
    std::vector<int> even_next, odd_next;
    for (int i = 0; i <= rays_count / 2; ++i) even_next.push_back(add_ray_node(rays, 2 * i, k + 1, out));
    const bool more = k + 1 < fronts;
    if (more)
      for (int i = 0; i < rays_count / 2; ++i) odd_next.push_back(add_free_node(odd_point(rays, 2 * i + 1, k + 1, 0.5), out));
    for (int i = 0; i < rays_count / 2; ++i) {
      const int e0 = even_k[i], e1 = even_next[i], f0 = even_k[i + 1], f1 = even_next[i + 1], o = odd_k[i];
      if (k == core) add_triangle(out, e0, o, f0, k + 1);
      add_triangle(out, e0, e1, o, k + 1);
      add_triangle(out, f0, o, f1, k + 1);
      if (!more) continue;
      add_triangle(out, o, e1, odd_next[i], k + 1);
      add_triangle(out, o, odd_next[i], f1, k + 1);
    }
    even_k = std::move(even_next);
    odd_k = std::move(odd_next);
  }
  out.layers = fronts;
  return out;
}

}  // namespace bicameral
