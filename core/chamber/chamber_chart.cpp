// File: chamber_chart.cpp
// Which chambers get a chart of their own, and a chamber laid there, then
// moved into the face chart (see chamber_chart.h).
#include "core/chamber/chamber_chart.h"

#include <algorithm>
#include <cmath>

#include "core/chamber/chamber_template.h"
#include "core/flatten/local_chart.h"
#include "core/mesh/status_macros.h"

namespace bicameral {
namespace {

// Patch radius of a chamber's own chart beyond R: its outer layer's nodes
// reach R + s_l, and the pattern's next ring must map without clamping.
constexpr double kOwnChartMarginSizes = 3.0;

// Where the face chart's scale stays within this factor of the source's
// over the chamber's disc, the chamber is laid in the face chart: the rim
// then stays within 2% of R of the geodesic circle, and an own chart would
// only add its rounding, which can flip the choice between near-equal
// corner patterns (chamber_template.cpp).
constexpr double kScaleTolerance = 1.02;

// The largest ratio of the face chart's stretch over the chamber's disc (on
// rings at R/2 and R, and at the side nodes) to the stretch at the source.
double scale_variation(const FaceChart& chart, const LocalChamber& c, const std::vector<Vec2>& points) {
  const double s0 = chart.stretch_at(c.source);
  double worst = 1.0;
  auto take = [&](const Vec2& q) {
    const double s = chart.stretch_at(q);
    worst = std::max({worst, s / s0, s0 / s});
  };
  constexpr int kRing = 24;
  for (double r : {0.5 * c.radius, c.radius})
    for (int k = 0; k < kRing; ++k)
      take(c.source + r * Vec2(std::cos(2 * M_PI * k / kRing), std::sin(2 * M_PI * k / kRing)));
  for (const std::vector<int>* side : {&c.side_a, &c.side_b})
    for (int i : *side) take(points[i]);
  return worst;
}

}  // namespace

absl::StatusOr<std::vector<std::unique_ptr<FaceChart>>> chamber_charts(const Surface& surface, const TopoFace& face,
                                                                       const FaceChart& chart,
                                                                       const std::vector<LocalChamber>& chambers,
                                                                       const std::vector<Vec2>& points,
                                                                       const CancelToken* cancel) {
  std::vector<std::unique_ptr<FaceChart>> out(chambers.size());
  if (chart.planar()) return out;
  for (std::size_t i = 0; i < chambers.size(); ++i) {
    if (cancel) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    const LocalChamber& c = chambers[i];
    if (scale_variation(chart, c, points) <= kScaleTolerance) continue;
    const double stretch = chart.stretch_at(c.source);
    const double radius = (c.zone_radius() + kOwnChartMarginSizes * c.size) * stretch;
    for (double grow : {1.0, 1.2, 1.5}) {
      auto own = chart_around(surface, face, chart.to_3d(c.source), grow * radius);
      if (own.ok()) {
        out[i] = *std::move(own);
        break;
      }
    }
  }
  return out;
}


absl::StatusOr<ChamberTemplate> build_chamber_template_in_own_chart(const LocalChamber& chamber,
                                                                    const std::vector<Vec2>& domain_points,
                                                                    const FaceChart& face_chart,
                                                                    const FaceChart& own_chart) {
  auto to_own = [&](const Vec2& q) { return own_chart.to_2d(face_chart.to_3d(q)); };
  const Vec3 source3 = face_chart.to_3d(chamber.source);
  LocalChamber own = chamber;
  own.source = own_chart.to_2d(source3);
  // Lengths in the face chart at the source → the same lengths on the
  // surface → own chart units.
  const double k = face_chart.stretch_at(chamber.source) / own_chart.stretch_at(own.source);
  own.radius *= k, own.size *= k, own.end_size *= k;
  for (double& r : own.layer_radii) r *= k;
  for (double& r : own.transition_radii) r *= k;
  const Vec2 ahead = own_chart.to_2d(face_chart.to_3d(chamber.source + chamber.size * chamber.direction)) - own.source;
  if (ahead.norm() > 0) own.direction = ahead / ahead.norm();
  // Only the source and side nodes are read by the template patterns.
  std::vector<Vec2> own_points = domain_points;
  if (chamber.source_point >= 0) own_points[chamber.source_point] = to_own(domain_points[chamber.source_point]);
  for (const std::vector<int>* side : {&chamber.side_a, &chamber.side_b})
    for (int i : *side) own_points[i] = to_own(domain_points[i]);

  BICAMERAL_ASSIGN_OR_RETURN(const ChamberTemplate laid, build_chamber_template(own, own_points));
  // Only the triangles in the zone can be advanced to, and those outside
  // whose nodes they all use can close a notch (tidy_clusters.cpp): these
  // and their nodes go to the face chart (two point locations per node),
  // the rest is dropped.
  ChamberTemplate t;
  t.layers = laid.layers;
  t.lattice = laid.lattice;
  std::vector<int> index(laid.nodes.size(), -1);
  auto node_of = [&](int i) {
    if (index[i] < 0) {
      index[i] = static_cast<int>(t.nodes.size());
      TemplateNode node = laid.nodes[i];
      if (node.domain_point >= 0)
        node.point = domain_points[node.domain_point];
      else if (i == laid.center)
        node.point = chamber.source;
      else
        node.point = face_chart.to_2d(own_chart.to_3d(node.point));
      t.nodes.push_back(node);
    }
    return index[i];
  };
  if (laid.center >= 0) t.center = node_of(laid.center);
  // The zone as the template decided it (a grid's own square), else tested here.
  std::vector<char> inside(laid.triangles.size());
  std::vector<int> kept_as(laid.triangles.size(), -1);
  for (std::size_t i = 0; i < laid.triangles.size(); ++i) {
    const auto& n = laid.triangles[i].nodes;
    inside[i] = !laid.in_zone.empty()
                    ? laid.in_zone[i]
                    : in_chamber_zone(own, (laid.nodes[n[0]].point + laid.nodes[n[1]].point + laid.nodes[n[2]].point) / 3);
    if (!inside[i]) continue;
    kept_as[i] = static_cast<int>(t.triangles.size());
    t.triangles.push_back({{node_of(n[0]), node_of(n[1]), node_of(n[2])}, laid.triangles[i].layer});
    t.in_zone.push_back(1);
  }
  for (std::size_t i = 0; i < laid.triangles.size(); ++i) {
    const auto& n = laid.triangles[i].nodes;
    if (inside[i] || index[n[0]] < 0 || index[n[1]] < 0 || index[n[2]] < 0) continue;
    kept_as[i] = static_cast<int>(t.triangles.size());
    t.triangles.push_back({{index[n[0]], index[n[1]], index[n[2]]}, laid.triangles[i].layer});
    t.in_zone.push_back(0);
  }
  // Cells keep their halves together (a lone half is dropped by the advance).
  for (std::size_t i = 0; i < laid.triangles.size(); ++i) {
    const int partner = laid.triangles[i].partner;
    if (kept_as[i] >= 0 && partner >= 0) t.triangles[kept_as[i]].partner = kept_as[partner];
  }
  return t;
}

}  // namespace bicameral
