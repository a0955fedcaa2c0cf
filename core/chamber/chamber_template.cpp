// File: chamber_template.cpp
// The rays of a chamber and the choice of pattern (see chamber_template.h).
#include "core/chamber/chamber_template.h"

#include <cmath>
#include <optional>

#include "absl/strings/str_format.h"
#include "core/boundary/quad_corner.h"
#include "core/chamber/template_patterns.h"
#include "core/sizing/chamber_layers.h"

namespace bicameral {
namespace {

constexpr double kTwoPi = 2 * M_PI;

// Counter-clockwise angle from u to v in [0, 2π).
double ccw_angle(const Vec2& u, const Vec2& v) {
  double a = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  return a < 0 ? a + kTwoPi : a;
}

// The smallest angle of the sector lattice's triangles for sector angle β.
double lattice_min_angle(double beta) { return std::min(beta, 0.5 * (M_PI - beta)); }

// Share of the template's triangles inside the zone with all angles >= 50°,
// plus a small weight on the worst one.
double template_score(const ChamberTemplate& t, const LocalChamber& c) {
  int good = 0, count = 0;
  double worst = 180;
  for (const TemplateTriangle& tr : t.triangles) {
    const Vec2 &a = t.nodes[tr.nodes[0]].point, &b = t.nodes[tr.nodes[1]].point, &d = t.nodes[tr.nodes[2]].point;
    if (((a + b + d) / 3 - c.source).norm() > c.zone_radius()) continue;
    const double angle = min_angle_deg(a, b, d);
    ++count, good += angle >= 50, worst = std::min(worst, angle);
  }
  return count ? static_cast<double>(good) / count + 1e-4 * worst : 0;
}

}  // namespace

ChamberRays::ChamberRays(const LocalChamber& chamber, const std::vector<Vec2>& domain_points, int sectors)
    : sectors_(std::max(1, sectors)), chamber_(&chamber), points_(&domain_points) {
  source_ = domain_points[chamber.source_point];
  opening_ = ccw_angle(side_point(chamber.side_b, 1) - source_, side_point(chamber.side_a, 1) - source_);
}

ChamberRays::ChamberRays(const LocalChamber& chamber, int sectors, std::vector<double> radii)
    : source_(chamber.source), sectors_(std::max(3, sectors)), closed_(true), opening_(kTwoPi),
      theta0_(std::atan2(chamber.direction.y(), chamber.direction.x())), radii_(std::move(radii)),
      chamber_(&chamber) {}

const std::vector<int>* ChamberRays::side(int r) const {
  if (closed_) return nullptr;
  if (r == 0) return &chamber_->side_b;
  if (r == sectors_) return &chamber_->side_a;
  return nullptr;
}

Vec2 ChamberRays::side_point(const std::vector<int>& s, int k) const {
  const int n = static_cast<int>(s.size());
  if (k <= n) return (*points_)[s[k - 1]];
  const Vec2 last = (*points_)[s[n - 1]];
  const Vec2 prev = n >= 2 ? (*points_)[s[n - 2]] : source_;
  return last + static_cast<double>(k - n) * (last - prev);
}

Vec2 ChamberRays::point(int r, int k) const {
  if (closed_) {
    const std::size_t n = radii_.size();
    double radius = k <= static_cast<int>(n) ? radii_[k - 1]
                                             : radii_[n - 1] + (k - static_cast<double>(n)) *
                                                                   (radii_[n - 1] - (n >= 2 ? radii_[n - 2] : 0.0));
    const double theta = theta0_ + kTwoPi * (r % sectors_) / sectors_;
    return source_ + radius * Vec2(std::cos(theta), std::sin(theta));
  }
  if (const auto* s = side(r)) return side_point(*s, k);
  return point_at(static_cast<double>(r) / sectors_, k);
}

Vec2 ChamberRays::point_at(double u, int k) const {
  const Vec2 pb = side_point(chamber_->side_b, k) - source_;
  const Vec2 pa = side_point(chamber_->side_a, k) - source_;
  // Opening of this front, kept near the opening at the source when the sides curve.
  double open = ccw_angle(pb, pa);
  if (open - opening_ > M_PI) open -= kTwoPi;
  if (opening_ - open > M_PI) open += kTwoPi;
  const double theta = std::atan2(pb.y(), pb.x()) + u * open;
  const double radius = (1 - u) * pb.norm() + u * pa.norm();
  return source_ + radius * Vec2(std::cos(theta), std::sin(theta));
}

int ChamberRays::domain_point(int r, int k) const {
  const auto* s = side(r);
  if (s == nullptr || k > static_cast<int>(s->size())) return -1;
  return (*s)[k - 1];
}

bool ChamberRays::forbidden(int r, int k) const {
  const auto* s = side(r);
  return s != nullptr && k > static_cast<int>(s->size());
}

int ChamberRays::fronts_to_cover(double radius) const {
  // The middle of a sector's chord is cos(β/2) as far from S as its ends.
  const double beta = std::min(opening_ / sectors_, 2 * M_PI / 3);
  const double shrink = std::cos(0.5 * beta);
  if (closed_) {
    int k = 1;
    while (k < kMaxChamberLayers && (point(0, k) - source_).norm() * shrink < radius) ++k;
    return std::min(k + 1, kMaxChamberLayers);
  }
  const int n = static_cast<int>(std::max(chamber_->side_a.size(), chamber_->side_b.size()));
  return std::min(static_cast<int>(std::ceil(n / shrink)) + 1, kMaxChamberLayers);
}

int add_ray_node(const ChamberRays& rays, int r, int k, ChamberTemplate& out) {
  TemplateNode node;
  node.point = rays.point(r, k);
  node.domain_point = rays.domain_point(r, k);
  node.forbidden = rays.forbidden(r, k);
  out.nodes.push_back(node);
  return static_cast<int>(out.nodes.size()) - 1;
}

namespace {

// The fronts out to R, then the transition rows' (chart units).
std::vector<double> with_transition(std::vector<double> radii, const LocalChamber& c) {
  const double rim = radii.empty() ? 0.0 : radii.back();
  for (double r : c.transition_radii) radii.push_back(rim + (r - c.radius));
  return radii;
}

// Grid coordinates of a lattice of spacing h: `layers` steps to the rim,
// the transition rows', then steps as wide as the last, `count` in all.
std::vector<double> grid_coordinates(double first, double h, int layers, const LocalChamber& c, int count) {
  std::vector<double> x;
  for (int k = 0; k < layers; ++k) x.push_back(first + k * h);
  x = with_transition(std::move(x), c);
  while (static_cast<int>(x.size()) < count) x.push_back(x.back() + (x.size() >= 2 ? x.back() - x[x.size() - 2] : h));
  return x;
}

absl::StatusOr<ChamberTemplate> interior_template(const LocalChamber& c) {
  const bool lattice = !graded_layers(c.layer_function, c.end_size);
  if (laid_as_polar_rings(c)) {
    // Graded quad chamber: polar rings on the layer radii (prepare_surface
    // refused graded right-triangle chambers in triangle faces, and layers
    // that polar rings do not fit), then the transition rows' rings.
    auto layers = chamber_layers(layer_request(c));
    if (!layers.ok()) return layers.status();
    layers->radii = with_transition(layers->radii, c);
    const int cells = polar_cells_per_turn(c.kind, *layers);
    if (absl::Status fit = check_polar_quad_fit(*layers, 2 * M_PI, cells); !fit.ok()) return fit;
    const ChamberRays rays(c, cells, layers->radii);
    return polar_rings_pattern(rays, static_cast<int>(layers->radii.size()));
  }
  if (c.triangle_shape == TriangleShape::kRight || lattice) {
    // Even spacing: s_l, or R / N when the layer count is given (centred
    // cells: 2R / N, N the quads' rings).
    const double h = c.centred_cells ? 2 * c.radius / c.layer_count : c.layer_count > 0 ? c.radius / c.layer_count : c.size;
    const double span = c.radius / h;
    if (!(span < kMaxChamberLayers)) return absl::ResourceExhaustedError("the chamber has too many layers");
    const int n = static_cast<int>(std::ceil(span * 1.5)) + 2 + c.transition_rows();
    if (c.triangle_shape == TriangleShape::kRight) {
      // A square zone keeps the grid's own square: R / h cell layers (an odd
      // ring count of quads: (N + 1) / 2 about the central cell), and the
      // transition rows.
      const int square_layers =
          c.centred_cells ? (c.layer_count + 1) / 2 : std::max(1, static_cast<int>(std::lround(span)));
      const int fronts = std::min(n, static_cast<int>(std::ceil(span)) + 2 + c.transition_rows());
      auto t = c.centred_cells
                   ? centred_square_grid_pattern(c, grid_coordinates(0.5 * h, h, square_layers, c, fronts))
                   : square_grid_pattern(ChamberRays(c, 4, grid_coordinates(h, h, square_layers, c, n)), fronts, false,
                                         c.quad_cells);
      if (t.ok() && c.shape == ChamberShape::kSquare) zone_by_layer(*t, square_layers + c.transition_rows());
      return t;
    }
    std::vector<double> radii;
    for (int k = 1; k <= n; ++k) radii.push_back(k * h);
    const ChamberRays rays(c, 6, std::move(radii));
    return triangle_lattice_pattern(rays, rays.fronts_to_cover(c.zone_radius()));
  }
  auto layers = chamber_layers(layer_request(c));
  if (!layers.ok()) return layers.status();
  if (const auto plan = polar_rows_plan(*layers)) return polar_rows_pattern(c, *layers, *plan);
  // Rows, then the transition rows' (their spacing 1.2 times their thickness, as the layers').
  const std::vector<double> radii = with_transition(layers->radii, c);
  std::vector<double> sizes = layers->sizes;
  for (std::size_t k = layers->radii.size(); k < radii.size(); ++k) sizes.push_back(1.2 * (radii[k] - radii[k - 1]));
  const ChamberRays rays(c, 6, radii);
  return rows_pattern(rays, sizes, static_cast<int>(radii.size()));
}

absl::StatusOr<ChamberTemplate> edge_template(const LocalChamber& c, const std::vector<Vec2>& points) {
  if (c.source_point < 0 || c.side_a.empty() || c.side_b.empty())
    return absl::InvalidArgumentError("an edge-based chamber needs boundary nodes on both sides of its source");
  const ChamberRays probe(c, points, 1);
  const double alpha = probe.opening();
  if (!(alpha > 1e-6 && alpha < kTwoPi - 1e-6))
    return absl::InvalidArgumentError(absl::StrFormat("degenerate opening %g rad at the chamber's source", alpha));
  if (laid_as_polar_rings(c)) {
    // Graded square cells: a sector of polar rings on the layer radii,
    // which the boundary stage put the side nodes on.
    auto layers = chamber_layers(layer_request(c));
    if (!layers.ok()) return layers.status();
    const int sectors = polar_ring_sectors(alpha, polar_cells_per_turn(c.kind, *layers));
    if (absl::Status fit = check_polar_quad_fit(*layers, alpha, sectors); !fit.ok()) return fit;
    const ChamberRays rays(c, points, sectors);
    return polar_rings_pattern(rays, static_cast<int>(layers->radii.size()));
  }
  if (c.triangle_shape == TriangleShape::kRight) {
    // The sector count whose cells are squarest: a cell is a rhombus of
    // angle β = α/m, scaled Jacobian sin β (a 135° corner: two sectors of
    // 67.5°, 0.924, not one of 135°, 0.707; rounding α/90° picks either).
    // Near 60° or 120° no rhombus is square enough, and the grid is mapped
    // in polar coordinates, if the boundary stage spaced the sides for it
    // (it does unless the faces at the vertex disagree on the spacing).
    QuadCornerPlan plan = plan_quad_corner(alpha);
    if (plan.polar) {
      const double spacing =
          0.5 * ((points[c.side_a[0]] - points[c.source_point]).norm() +
                 (points[c.side_b[0]] - points[c.source_point]).norm()) / c.size;
      if (std::abs(std::log(spacing / plan.side_factor)) >= std::abs(std::log(spacing)))
        plan = {affine_grid_sectors(alpha), false, 1.0};
    }
    const ChamberRays rays(c, points, plan.sectors);
    auto t = square_grid_pattern(rays, rays.fronts_to_cover(c.zone_radius()), plan.polar, c.quad_cells);
    // A square zone: the grid's own square, as far as the sides' nodes in R.
    if (t.ok() && c.shape == ChamberShape::kSquare)
      zone_by_layer(*t, static_cast<int>(std::min(c.side_a.size(), c.side_b.size())));
    return t;
  }
  int best = 1;
  for (int m = 2; m <= 8; ++m)
    if (lattice_min_angle(alpha / m) > lattice_min_angle(alpha / best)) best = m;
  const bool even = !graded_layers(c.layer_function, c.end_size);
  if (even && lattice_min_angle(alpha / best) >= 48.0 * M_PI / 180) {
    const ChamberRays rays(c, points, best);
    return triangle_lattice_pattern(rays, rays.fronts_to_cover(c.zone_radius()));
  }
  // A layer function's fronts: the boundary stage put the side nodes on
  // them (chamber_size_field.h); the spacing along each is the layers'.
  // Layers too thick for one row each are staggered rays.
  std::optional<ChamberFronts> layered;
  if (c.layer_function != LayerFunction::kConstant) {
    auto layers = chamber_layers(layer_request(c));
    if (!layers.ok()) return layers.status();
    if (staggered_fronts(*layers)) return staggered_rays_pattern(c, points);
    layered = chamber_fronts(*layers, false);
  }
  // Rows: the sector count whose template scores best (share of triangles
  // with all angles >= 50°, then the worst angle).
  absl::StatusOr<ChamberTemplate> best_rows = absl::InternalError("no rows template");
  double best_score = -1;
  const int m0 = std::max(1, static_cast<int>(std::lround(alpha / (M_PI / 3))));
  for (int m = std::max(1, m0 - 1); m <= m0 + 1; ++m) {
    const ChamberRays rays(c, points, m);
    const int fronts = rays.fronts_to_cover(c.zone_radius());
    // Spacing along front k: the boundary's own spacing there (the edge law),
    // or the layers'.
    auto spacing = [&](int r, int k) {
      return (rays.point(r, k) - (k == 1 ? rays.source() : rays.point(r, k - 1))).norm();
    };
    std::vector<double> sizes;
    for (int k = 1; k <= fronts; ++k)
      sizes.push_back(layered && k <= static_cast<int>(layered->spacing.size())
                          ? layered->spacing[k - 1]
                          : 0.5 * (spacing(0, k) + spacing(m, k)));
    auto t = rows_pattern(rays, sizes, fronts);
    if (!t.ok()) return t.status();
    const double score = template_score(*t, c);
    if (score > best_score) best_score = score, best_rows = std::move(t);
  }
  return best_rows;
}

}  // namespace

bool laid_as_polar_rings(const LocalChamber& c) {
  return graded_layers(c.layer_function, c.end_size) && c.triangle_shape == TriangleShape::kRight;
}

absl::StatusOr<ChamberTemplate> build_chamber_template(const LocalChamber& chamber,
                                                       const std::vector<Vec2>& domain_points) {
  if (chamber.kind == SourceKind::kFacePoint) return interior_template(chamber);
  return edge_template(chamber, domain_points);
}

}  // namespace bicameral
