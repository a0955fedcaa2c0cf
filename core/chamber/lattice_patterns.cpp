// File: lattice_patterns.cpp
// The two regular patterns of template_patterns.h: the sector triangle
// lattice (equilateral for 60° sectors) and the square grid (right
// isosceles triangles). Both are exact subdivisions, so every node but the
// source has the valence of the regular lattice.
#include <cmath>

#include "absl/strings/str_format.h"
#include "core/chamber/template_patterns.h"

namespace bicameral {
namespace {

int add_center(const ChamberRays& rays, ChamberTemplate& out) {
  TemplateNode c;
  c.point = rays.source();
  c.domain_point = rays.center_point();
  out.nodes.push_back(c);
  out.center = static_cast<int>(out.nodes.size()) - 1;
  return out.center;
}

int add_free_node(const Vec2& p, ChamberTemplate& out) {
  TemplateNode n;
  n.point = p;
  out.nodes.push_back(n);
  return static_cast<int>(out.nodes.size()) - 1;
}

absl::Status check_budget(std::size_t triangles) {
  if (triangles > kMaxTemplateTriangles)
    return absl::ResourceExhaustedError(absl::StrFormat(
        "a chamber template would have %d triangles, more than %d", triangles, kMaxTemplateTriangles));
  return absl::OkStatus();
}

// Ray nodes of fronts 1..fronts: nodes[r][k - 1]; a closed chamber's ray m is ray 0.
std::vector<std::vector<int>> ray_nodes(const ChamberRays& rays, int fronts, ChamberTemplate& out) {
  const int m = rays.sectors();
  std::vector<std::vector<int>> nodes(m + 1);
  for (int r = 0; r <= m; ++r) {
    if (r == m && rays.closed()) {
      nodes[m] = nodes[0];
      break;
    }
    for (int k = 1; k <= fronts; ++k) nodes[r].push_back(add_ray_node(rays, r, k, out));
  }
  return nodes;
}

}  // namespace

absl::StatusOr<ChamberTemplate> triangle_lattice_pattern(const ChamberRays& rays, int fronts) {
  const int m = rays.sectors();
  if (auto st = check_budget(static_cast<std::size_t>(m) * fronts * fronts); !st.ok()) return st;
  ChamberTemplate out;
  const int center = add_center(rays, out);
  const auto ray = ray_nodes(rays, fronts, out);
  // Front k, sector s: node i of its chord (i = 0 .. k) is row[s][i].
  std::vector<std::vector<int>> previous;  // front k - 1
  for (int k = 1; k <= fronts; ++k) {
    std::vector<std::vector<int>> row(m);
    for (int s = 0; s < m; ++s) {
      const int a = ray[s][k - 1], b = ray[s + 1][k - 1];
      row[s].push_back(a);
      for (int i = 1; i < k; ++i) {
        const double u = static_cast<double>(i) / k;
        row[s].push_back(add_free_node((1 - u) * out.nodes[a].point + u * out.nodes[b].point, out));
      }
      row[s].push_back(b);
    }
    for (int s = 0; s < m; ++s) {
      auto lower = [&](int i) { return k == 1 ? center : previous[s][i]; };
      const auto& upper = row[s];
      for (int i = 0; i < k; ++i) out.triangles.push_back({{lower(i), upper[i], upper[i + 1]}, k});
      for (int i = 0; i + 1 < k; ++i) out.triangles.push_back({{lower(i), upper[i + 1], lower(i + 1)}, k});
    }
    previous = std::move(row);
  }
  out.layers = fronts;
  // Exact only about an interior source: along a boundary the side nodes
  // follow the edge's size law, and relaxation evens the rows out.
  out.lattice = rays.closed();
  return out;
}

namespace {

// The point at fractional front t on ray r: between its nodes k and k + 1
// (k = 0 is the source).
Vec2 ray_point_at(const ChamberRays& rays, int r, double t) {
  const int k = static_cast<int>(std::floor(t));
  const Vec2 lo = k == 0 ? rays.source() : rays.point(r, k);
  return lo + (t - k) * (rays.point(r, k + 1) - lo);
}

// The quadrant's grid point (i, j) in polar coordinates (quad_corner.h):
// radius hypot(i, j) and angle atan2(j, i) over 90°, carried onto the
// sector between rays s and s + 1 (radius and angle interpolated between
// them, so the sides' own spacing sets the scale).
Vec2 polar_grid_point(const ChamberRays& rays, int s, int i, int j) {
  const double t = std::hypot(i, j), u = std::atan2(j, i) / M_PI_2;
  const Vec2 pb = ray_point_at(rays, s, t) - rays.source(), pa = ray_point_at(rays, s + 1, t) - rays.source();
  const double open = std::atan2(pb.x() * pa.y() - pb.y() * pa.x(), pb.dot(pa));
  const double theta = std::atan2(pb.y(), pb.x()) + u * open;
  const double radius = (1 - u) * pb.norm() + u * pa.norm();
  return rays.source() + radius * Vec2(std::cos(theta), std::sin(theta));
}

}  // namespace

absl::StatusOr<ChamberTemplate> square_grid_pattern(const ChamberRays& rays, int fronts, bool polar, bool paired) {
  const int m = rays.sectors();
  if (auto st = check_budget(2 * static_cast<std::size_t>(m) * fronts * fronts); !st.ok()) return st;
  ChamberTemplate out;
  const int center = add_center(rays, out);
  const auto ray = ray_nodes(rays, fronts, out);
  const Vec2 S = rays.source();
  for (int s = 0; s < m; ++s) {
    // grid[i][j]: i steps along ray s, j along ray s + 1.
    std::vector<std::vector<int>> grid(fronts + 1, std::vector<int>(fronts + 1, -1));
    grid[0][0] = center;
    for (int k = 1; k <= fronts; ++k) grid[k][0] = ray[s][k - 1], grid[0][k] = ray[s + 1][k - 1];
    for (int i = 1; i <= fronts; ++i)
      for (int j = 1; j <= fronts; ++j)
        grid[i][j] = add_free_node(polar ? polar_grid_point(rays, s, i, j)
                                         : out.nodes[grid[i][0]].point + out.nodes[grid[0][j]].point - S,
                                   out);
    for (int i = 0; i < fronts; ++i)
      for (int j = 0; j < fronts; ++j) {
        // The diagonal that points away from the source: eight triangles meet at an interior S.
        const int layer = std::max(i, j) + 1;
        const int first = static_cast<int>(out.triangles.size());
        out.triangles.push_back({{grid[i][j], grid[i + 1][j], grid[i + 1][j + 1]}, layer, paired ? first + 1 : -1});
        out.triangles.push_back({{grid[i][j], grid[i + 1][j + 1], grid[i][j + 1]}, layer, paired ? first : -1});
      }
  }
  out.layers = fronts;
  out.lattice = true;
  return out;
}

absl::StatusOr<ChamberTemplate> centred_square_grid_pattern(const LocalChamber& c, const std::vector<double>& edges) {
  const int fronts = static_cast<int>(edges.size());
  if (fronts < 1 || !(edges[0] > 0)) return absl::InvalidArgumentError("a centred grid needs its cell edges");
  if (auto st = check_budget(2 * static_cast<std::size_t>(2 * fronts + 1) * (2 * fronts + 1)); !st.ok()) return st;
  ChamberTemplate out;
  const Vec2 u = c.direction, v(-u.y(), u.x());
  // Node (i, j), i, j in [-fronts, fronts], is the cell corner at
  // (x(i), x(j)) along (u, v), x(i) = edges[i - 1] for i >= 1 and
  // -edges[-i] for i <= 0; cell (a, b), a, b in [-(fronts - 1), fronts - 1],
  // spans nodes a..a+1, b..b+1, the central one (0, 0) about the source.
  const int n = 2 * fronts;  // nodes per row
  auto node = [&](int i, int j) { return (i + fronts) * (n + 1) + (j + fronts); };
  auto x = [&](int i) { return i >= 1 ? edges[i - 1] : -edges[-i]; };
  for (int i = -fronts; i <= fronts; ++i)
    for (int j = -fronts; j <= fronts; ++j) add_free_node(c.source + x(i) * u + x(j) * v, out);
  for (int a = -(fronts - 1); a <= fronts - 1; ++a)
    for (int b = -(fronts - 1); b <= fronts - 1; ++b) {
      // Corners of cell (a, b): nodes (a, b), (a + 1, b), (a + 1, b + 1), (a, b + 1).
      const int p00 = node(a, b), p10 = node(a + 1, b), p11 = node(a + 1, b + 1), p01 = node(a, b + 1);
      const int layer = std::max(std::abs(a), std::abs(b)) + 1;
      const int first = static_cast<int>(out.triangles.size());
      // The diagonal away from the source (either one for the central cell).
      if ((a >= 0) == (b >= 0)) {
        out.triangles.push_back({{p00, p10, p11}, layer, first + 1});
        out.triangles.push_back({{p00, p11, p01}, layer, first});
      } else {
        out.triangles.push_back({{p00, p10, p01}, layer, first + 1});
        out.triangles.push_back({{p10, p11, p01}, layer, first});
      }
    }
  out.layers = fronts;
  out.lattice = true;
  return out;
}

void zone_by_layer(ChamberTemplate& t, int layers) {
  t.in_zone.assign(t.triangles.size(), 0);
  for (std::size_t i = 0; i < t.triangles.size(); ++i) t.in_zone[i] = t.triangles[i].layer <= layers;
}

}  // namespace bicameral
