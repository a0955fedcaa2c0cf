// File: chamber_chart.cpp
// A chamber laid in its own chart, then moved into the face chart (see
// chamber_chart.h).
#include "core/chamber/chamber_chart.h"

#include "core/chamber/chamber_template.h"
#include "core/mesh/status_macros.h"

namespace bicameral {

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
  std::vector<char> inside(laid.triangles.size());
  for (std::size_t i = 0; i < laid.triangles.size(); ++i) {
    const auto& n = laid.triangles[i].nodes;
    inside[i] = in_chamber_zone(own, (laid.nodes[n[0]].point + laid.nodes[n[1]].point + laid.nodes[n[2]].point) / 3);
    if (!inside[i]) continue;
    t.triangles.push_back({{node_of(n[0]), node_of(n[1]), node_of(n[2])}, laid.triangles[i].layer});
    t.in_zone.push_back(1);
  }
  for (std::size_t i = 0; i < laid.triangles.size(); ++i) {
    const auto& n = laid.triangles[i].nodes;
    if (inside[i] || index[n[0]] < 0 || index[n[1]] < 0 || index[n[2]] < 0) continue;
    t.triangles.push_back({{index[n[0]], index[n[1]], index[n[2]]}, laid.triangles[i].layer});
    t.in_zone.push_back(0);
  }
  return t;
}

}  // namespace bicameral
