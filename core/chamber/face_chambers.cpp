// File: face_chambers.cpp
#include "core/chamber/face_chambers.h"

#include <cmath>

#include "core/sizing/chamber_size_field.h"
#include "core/sizing/element_sizes.h"

namespace bicameral {
namespace {

LocalChamber base_chamber(const LoopSegment& seg, const LocalControl& control, const Vec3& source,
                          const FaceChart& chart) {
  LocalChamber c;
  c.control = seg.control;
  c.kind = control.kind;
  c.source = chart.to_2d(source);
  const double stretch = chart.stretch_at(c.source);
  c.radius = control.radius / stretch;
  c.size = control.local_size / stretch;
  c.end_size = control.chamber_end_size > 0 ? control.chamber_end_size / stretch : 0;
  c.shape = control.shape == ChamberShape::kSquare ? ChamberShape::kSquare : ChamberShape::kCircle;
  const Vec2 d = chart.to_2d(source + control.direction) - c.source;
  c.direction = d.norm() > 0 ? Vec2(d / d.norm()) : Vec2::UnitX();
  c.triangle_shape = control.triangle_shape;
  c.layer_function = control.layer_function;
  c.layer_count = control.layer_count;
  for (double r : control.layer_radii) c.layer_radii.push_back(r / stretch);
  return c;
}

// Position in seg.nodes of the source node, or -1 when the segment lacks it.
int source_position(const LoopSegment& seg, const std::vector<LoopNode>& loop, const Vec3& source, double radius) {
  int best = -1;
  double best_d = INFINITY;
  for (std::size_t i = 0; i < seg.nodes.size(); ++i) {
    const double d = (loop[seg.nodes[i]].point - source).norm();
    if (d < best_d) best_d = d, best = static_cast<int>(i);
  }
  // The discretization puts a node exactly on every source; anything farther
  // than rounding means the source is not on this loop.
  return best_d <= 1e-9 * std::max(1.0, radius) + 1e-12 * source.norm() ? best : -1;
}

// A side follows the boundary only while it stays nearly straight seen from
// the source (within kSideTurn of its first node's direction): the fronts
// are laid on rays from the source, and past a corner of the boundary they
// would fold. The nodes beyond are left to the residual.
constexpr double kSideTurnDeg = 30.0;
// A side along an arc that bends by more than this within R, either way (a
// slot's end: 73 degrees in 6; a tube's rim), shears the rows beside it
// even while each node and the view from the source stay under kSideTurn.
constexpr double kSideBendDeg = 45.0;

// Trims `side` (nearest node first) where it stops being straight; the face
// interior lies to the left of the side's walk when interior_left (side_b),
// to its right otherwise (side_a).
// @return true if the side was cut along an arc that bends either way (round
//         a hole or a slot's end, along a tube's rim) or at a corner turning
//         away from the interior: the rows along such a side are sheared
//         before it ends and the gap it leaves widens from nothing, so the
//         chamber yields.
bool trim_side(std::vector<int>& side, const Vec2& source, const std::vector<Vec2>& points, bool interior_left) {
  if (side.empty()) return false;
  const Vec2 first = points[side[0]] - source;
  const double limit = std::cos(kSideTurnDeg * M_PI / 180);
  // Turns to the left (> 0) seen along the walk, signed so that > 0 is away from the interior.
  const auto away_of = [&](const Vec2& u, const Vec2& v) {
    const double left = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
    return interior_left ? -left : left;
  };
  double bend = 0;  // the boundary's turn so far (corners end the side), radians; > 0 away from the interior
  for (std::size_t k = 1; k < side.size(); ++k) {
    // The boundary's turn at side[k - 1].
    const Vec2 in = points[side[k - 1]] - (k >= 2 ? points[side[k - 2]] : source);
    const Vec2 out = points[side[k]] - points[side[k - 1]];
    const double turn = away_of(in, out);
    // A corner inside R (an edge point's zone wrapping the face's corner):
    // the side ends there, and the lattice beyond it is clipped by the
    // boundary. A corner turning away from the interior would leave a thin
    // wedge between the lattice and the boundary instead: the chamber yields.
    if (in.dot(out) < limit * in.norm() * out.norm()) {
      side.resize(k);
      return turn > 0;
    }
    // Along an arc either way (round a hole or a slot's end, along a tube's
    // rim) the rows beside the side shear and the gap left between them and
    // the arc widens from nothing, long before the view from the source
    // turns 30 degrees: past kSideBend the chamber yields.
    bend += turn;
    if (std::abs(bend) > kSideBendDeg * M_PI / 180) {
      side.resize(k);
      return true;
    }
    const Vec2 d = points[side[k]] - source;
    if (first.dot(d) < limit * first.norm() * d.norm()) {
      side.resize(k);
      return away_of(first, d) > 0;
    }
  }
  return false;
}

// Transition rows about a boundary source (triangle faces): each side goes
// on along its loop for as many nodes as rows (the boundary's spacing
// beyond R, which the control's law grades), while both stay nearly
// straight; a row ends at the farther of the two sides' nodes. Sides
// trimmed at a turn inside R get none.
void extend_sides(LocalChamber& c, const LoopSegment& seg, int p, int loop_size, int first, int rows,
                  const std::vector<Vec2>& points) {
  const int n = static_cast<int>(seg.nodes.size());
  if (rows <= 0 || n + 2 * rows >= loop_size) return;
  if (static_cast<int>(c.side_b.size()) != n - 1 - p || static_cast<int>(c.side_a.size()) != p) return;
  const Vec2 da = points[c.side_a[0]] - c.source, db = points[c.side_b[0]] - c.source;
  const double limit = std::cos(kSideTurnDeg * M_PI / 180);
  auto straight = [&](const Vec2& first_dir, int point) {
    const Vec2 d = points[point] - c.source;
    return first_dir.dot(d) >= limit * first_dir.norm() * d.norm();
  };
  for (int j = 1; j <= rows; ++j) {
    const int pb = first + (seg.nodes.back() + j) % loop_size;
    const int pa = first + (seg.nodes.front() - j + loop_size) % loop_size;
    if (!straight(db, pb) || !straight(da, pa)) break;
    c.side_b.push_back(pb), c.side_a.push_back(pa);
    c.transition_radii.push_back(std::max((points[pa] - c.source).norm(), (points[pb] - c.source).norm()));
  }
}

// Boundary spacing under this share of the control's law inside its zone
// means the geometry (a curvature, a narrow face, a sharp corner, a short
// edge) asked for finer sizes there than the chamber's: layered at its own
// size, the chamber would meet those nodes with slivers.
constexpr double kYieldShare = 0.6;

// The zone's boundary, from the source along both sides of the segment, is
// spaced as the control's law asks (not much finer).
bool boundary_follows_law(const LoopSegment& seg, const std::vector<LoopNode>& loop, int p, const Vec3& source,
                          const LocalControl& control, const EdgeSizeLaw& law, const LayeredLaw* layered) {
  // A layered control spaces its edges by its fronts (LayeredLaw::boundary_spacing).
  const auto spacing = [&](double r) { return layered ? layered->boundary_spacing(r) : law.size_at(r); };
  const int n = static_cast<int>(seg.nodes.size());
  for (const int step : {1, -1}) {
    Vec3 previous = loop[seg.nodes[p]].point;
    for (int k = 1; k < n; ++k) {
      const int i = p + step * k;
      const int pos = seg.whole_loop ? (i % n + n) % n : i;
      if (pos < 0 || pos >= n) break;
      const Vec3& q = loop[seg.nodes[pos]].point;
      const double r = (0.5 * (previous + q) - source).norm();
      if (r > control.radius) break;
      if ((q - previous).norm() < kYieldShare * spacing(r)) return false;
      previous = q;
    }
  }
  return true;
}

// The chambers of the loop segments, in the face chart at their own size.
std::vector<LocalChamber> segment_chambers(const std::vector<LoopSegment>& segments,
                                           const std::vector<std::vector<LoopNode>>& loops,
                                           const std::vector<int>& first_point, const VirtualGeometry& vg,
                                           const std::vector<LocalControl>& controls, const FaceChart& chart,
                                           const std::vector<Vec2>& points, bool triangles) {
  std::vector<LocalChamber> out;
  for (const LoopSegment& seg : segments) {
    const LocalControl& control = controls[seg.control];
    const Vec3 source = vg.sources[seg.control].position;
    if (seg.loop < 0) {
      LocalChamber c = base_chamber(seg, control, source, chart);
      c.kind = SourceKind::kFacePoint;
      out.push_back(std::move(c));
      continue;
    }
    const auto& loop = loops[seg.loop];
    const int p = source_position(seg, loop, source, control.radius);
    if (p < 0) continue;
    // Where the geometry is finer, the chamber yields: its zone is left to
    // the residual mesher, which follows the finer of the two.
    if (!boundary_follows_law(seg, loop, p, source, control, vg.laws[seg.control], vg.layered_of(seg.control)))
      continue;
    LocalChamber c = base_chamber(seg, control, source, chart);
    auto point_of = [&](int pos) { return first_point[seg.loop] + seg.nodes[pos]; };
    c.source_point = point_of(p);
    const int n = static_cast<int>(seg.nodes.size());
    if (seg.whole_loop) {
      // The whole loop is in the zone: each side takes half of it.
      for (int k = 1; k <= (n - 1) / 2; ++k) c.side_b.push_back(point_of((p + k) % n));
      for (int k = 1; k <= n / 2 - 1; ++k) c.side_a.push_back(point_of((p - k + n) % n));
    } else {
      for (int i = p + 1; i < n; ++i) c.side_b.push_back(point_of(i));
      for (int i = p - 1; i >= 0; --i) c.side_a.push_back(point_of(i));
    }
    const bool a_curves_away = trim_side(c.side_a, c.source, points, false);
    const bool b_curves_away = trim_side(c.side_b, c.source, points, true);
    if (a_curves_away || b_curves_away || c.side_a.empty() || c.side_b.empty()) continue;
    if (!seg.whole_loop && triangles)
      extend_sides(c, seg, p, static_cast<int>(loop.size()), first_point[seg.loop], control.transition_layers, points);
    out.push_back(std::move(c));
  }
  return out;
}

// The face's own quad axis: the mean of its boundary segments' directions
// modulo 90° (each as (cos 4θ, sin 4θ), weighted by length), so an
// interior chamber's lattice lines up with the sides the residual meets.
// A face without a dominant direction (a disc) keeps the chart's x axis.
double principal_direction(const std::vector<std::vector<LoopNode>>& loops, const std::vector<int>& first_point,
                           const std::vector<Vec2>& points) {
  Vec2 sum = Vec2::Zero();
  double length = 0;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const int n = static_cast<int>(loops[l].size());
    for (int i = 0; i < n; ++i) {
      const Vec2 d = points[first_point[l] + (i + 1) % n] - points[first_point[l] + i];
      const double theta = std::atan2(d.y(), d.x());
      sum += d.norm() * Vec2(std::cos(4 * theta), std::sin(4 * theta));
      length += d.norm();
    }
  }
  if (!(length > 0) || sum.norm() < 1e-3 * length) return 0;
  return 0.25 * std::atan2(sum.y(), sum.x());
}

// The chamber as its element type lays it: a quad face's at twice its size
// in square cells; the zone and the direction defaults.
void finish_chamber(LocalChamber& c, const SizingRequest& sizing, double principal) {
  const bool quads = sizing.element_type == ElementType::kQuad;
  const LocalControl& control = sizing.local_controls[c.control];
  const bool graded = graded_layers(c.layer_function, c.end_size);
  // Quads: a square zone unless graded (polar rings) or asked otherwise.
  if (control.shape == ChamberShape::kDefault && quads && !graded) c.shape = ChamberShape::kSquare;
  if (control.direction.isZero() && c.kind == SourceKind::kFacePoint)
    c.direction = Vec2(std::cos(principal), std::sin(principal));
  if (!quads) return;
  c.size *= kQuadTriangleFactor, c.end_size *= kQuadTriangleFactor;
  c.triangle_shape = TriangleShape::kRight, c.quad_cells = true;
  if (graded) return;
  // A lattice layer splits into two rings of quads; an odd ring count
  // (face points only, prepare_surface checked) centres the cells.
  c.centred_cells = c.layer_count % 2 != 0;
  if (!c.centred_cells) c.layer_count /= 2;
}

// Transition rows about a face point (LocalControl::transition_layers):
// each row as thick as the control's law asks at its inner front, in the
// chamber's units (a quad face's cells are twice its quads), and at most
// beta times the row before; the first follows the rim's own spacing.
void face_point_transition(LocalChamber& c, const SizingRequest& sizing, const VirtualGeometry& vg,
                           const FaceChart& chart) {
  const LocalControl& control = sizing.local_controls[c.control];
  if (control.transition_layers <= 0) return;
  const LayeredLaw* layered = vg.layered_of(c.control);
  const EdgeSizeLaw* law = layered ? &*layered->beyond : &vg.laws[c.control];
  const double factor = triangle_size_factor(sizing.element_type);
  const double stretch = chart.stretch_at(c.source);
  const double beta = sizing.beta > 1 ? sizing.beta : 1.4;
  // The rim's spacing: the lattice's, or the last layer's thickness.
  double t = c.centred_cells ? 2 * c.radius / c.layer_count : c.layer_count > 0 ? c.radius / c.layer_count : c.size;
  if (graded_layers(c.layer_function, c.end_size)) {
    auto layers = chamber_layers(layer_request(c));
    if (layers.ok()) t = layers->radii.size() >= 2 ? layers->radii.back() - layers->radii[layers->radii.size() - 2]
                                                   : layers->radii.back();
  }
  double rho = c.radius;
  for (int j = 0; j < control.transition_layers; ++j) {
    t = std::min(beta * t, factor * law->size_at(rho * stretch) / stretch);
    rho += t;
    c.transition_radii.push_back(rho);
  }
}
}  // namespace

std::vector<LocalChamber> face_chambers(int face_index, const std::vector<std::vector<LoopNode>>& loops,
                                        const BoundaryDiscretization& boundary, const VirtualGeometry& vg,
                                        const SizingRequest& sizing, const FaceChart& chart,
                                        const std::vector<Vec2>& points) {
  if (sizing.local_controls.empty()) return {};
  std::vector<int> first_point;
  int next = 0;
  for (const auto& loop : loops) first_point.push_back(next), next += static_cast<int>(loop.size());
  const auto segments = find_loop_segments(face_index, loops, boundary, vg, sizing.local_controls);
  std::vector<LocalChamber> chambers =
      segment_chambers(segments, loops, first_point, vg, sizing.local_controls, chart, points,
                       sizing.element_type == ElementType::kTriangle);
  const double principal = principal_direction(loops, first_point, points);
  for (LocalChamber& c : chambers) {
    finish_chamber(c, sizing, principal);
    if (c.kind == SourceKind::kFacePoint) face_point_transition(c, sizing, vg, chart);
  }
  return chambers;
}

}  // namespace bicameral
