// File: build_virtual_geometry.cpp
// Sources → zones along the edges → soft points (overlaps merged) →
// virtual vertices → one size profile per edge.
#include "core/boundary/build_virtual_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <queue>

#include "absl/strings/str_format.h"
#include "core/boundary/quad_corner.h"
#include "core/boundary/resolve_sources.h"
#include "core/mesh/status_macros.h"
#include "core/sizing/chamber_size_field.h"
#include "core/sizing/combined_size.h"

namespace bicameral {
namespace {

StageTwoLaw stage_two_law(StageTwoKind k) {
  switch (k) {
    case StageTwoKind::kParabolic: return StageTwoLaw::kParabolic;
    case StageTwoKind::kLinear: return StageTwoLaw::kLinear;
    case StageTwoKind::kGeometric: return StageTwoLaw::kGeometric;
  }
  return StageTwoLaw::kParabolic;
}

absl::StatusOr<EdgeSizeLaw> law_of(const LocalControl& c, const SizingRequest& sizing, int index) {
  EdgeSizeLawParams p;
  p.local_size = c.local_size;
  p.radius = c.radius;
  p.global_size = sizing.global_size;
  p.beta = sizing.beta;
  p.law = stage_two_law(c.stage_two);
  p.scheme = c.transition == TransitionKind::kImmediate ? TransitionScheme::kImmediate : TransitionScheme::kStaged;
  if (c.chamber_end_size > 0) p.chamber_end_size = c.chamber_end_size;
  auto law = EdgeSizeLaw::create(p);
  if (!law.ok())
    return absl::InvalidArgumentError(
        absl::StrFormat("sizing.local_controls[%d]: %s", index, law.status().message()));
  return law;
}

// Distance along the edges from the source to every vertex (Dijkstra),
// explored only as far as `reach`.
std::vector<double> vertex_distances(const Topology& topo, const std::vector<Polyline3>& lines,
                                     const SourcePoint& src, double reach) {
  std::vector<double> dist(topo.vertices.size(), kUnreached);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  auto relax = [&](int v, double d) {
    if (d < dist[v] && d <= reach) dist[v] = d, queue.push({d, v});
  };
  if (src.kind == SourceKind::kFaceVertex) relax(src.vertex, 0.0);
  if (src.kind == SourceKind::kEdgePoint) {
    const TopoEdge& e = topo.edges[src.edge];
    relax(e.v0, src.arc);
    relax(e.v1, lines[src.edge].length() - src.arc);
  }
  while (!queue.empty()) {
    auto [d, v] = queue.top();
    queue.pop();
    if (d > dist[v]) continue;
    for (int e : topo.vertices[v].edges) {
      const TopoEdge& edge = topo.edges[e];
      const double length = lines[e].length();
      relax(edge.v0 == v ? edge.v1 : edge.v0, d + length);
    }
  }
  return dist;
}

struct ZoneInterval {
  int control;
  double lo, hi;  // arc interval on the edge inside the zone
};

// Arc intervals of an edge inside a control's zone of radius R.
void zone_intervals(const TopoEdge& edge, double length, const SourcePoint& src, int edge_index,
                    const std::vector<double>& vdist, double radius, std::vector<ZoneInterval>& out) {
  const int c = src.control;
  if (src.kind == SourceKind::kEdgePoint && src.edge == edge_index) {
    double lo = src.arc - radius, hi = src.arc + radius;
    if (edge.closed() && lo < 0) out.push_back({c, length + lo, length}), lo = 0;
    if (edge.closed() && hi > length) out.push_back({c, 0, hi - length}), hi = length;
    out.push_back({c, std::max(0.0, lo), std::min(length, hi)});
    return;
  }
  const double d0 = vdist[edge.v0], d1 = vdist[edge.v1];
  if (d0 < radius) out.push_back({c, 0.0, std::min(length, radius - d0)});
  if (d1 < radius) out.push_back({c, std::max(0.0, length - (radius - d1)), length});
}

// Soft points of one edge: interval ends inside the edge; two zones that
// overlap give one soft point at the middle of the overlap; an end inside
// another interval is dropped.
std::vector<SoftPoint> soft_points_on_edge(int edge, double length, std::vector<ZoneInterval> zones) {
  std::sort(zones.begin(), zones.end(), [](const ZoneInterval& a, const ZoneInterval& b) { return a.lo < b.lo; });
  const double tiny = 1e-12 * length;
  std::vector<bool> lo_used(zones.size(), false), hi_used(zones.size(), false);
  std::vector<SoftPoint> out;
  for (std::size_t i = 0; i + 1 < zones.size(); ++i) {
    const ZoneInterval &a = zones[i], &b = zones[i + 1];
    if (a.control != b.control && b.lo < a.hi && b.hi > a.hi && b.lo > a.lo) {
      out.push_back({edge, 0.5 * (b.lo + a.hi), {a.control, b.control}});
      hi_used[i] = lo_used[i + 1] = true;
    }
  }
  // Inside another interval: of another zone, or of the same zone reached
  // from the edge's other end (an edge shorter than R whose far vertex is
  // in the zone too: its interval from that side ends inside the one from
  // the source's side, which is no end of the zone).
  auto inside_other = [&](double s, std::size_t i) {
    for (std::size_t j = 0; j < zones.size(); ++j)
      if (j != i && s > zones[j].lo + tiny && s < zones[j].hi - tiny) return true;
    return false;
  };
  for (std::size_t i = 0; i < zones.size(); ++i)
    for (int end = 0; end < 2; ++end) {
      const double s = end == 0 ? zones[i].lo : zones[i].hi;
      if ((end == 0 ? lo_used[i] : hi_used[i]) || s <= tiny || s >= length - tiny) continue;
      if (inside_other(s, i)) continue;
      out.push_back({edge, s, {zones[i].control}});
    }
  std::sort(out.begin(), out.end(), [](const SoftPoint& a, const SoftPoint& b) { return a.arc < b.arc; });
  // Ends of two zones of the same control (a closed edge) can coincide.
  out.erase(std::unique(out.begin(), out.end(),
                        [&](const SoftPoint& a, const SoftPoint& b) { return b.arc - a.arc <= tiny; }),
            out.end());
  return out;
}

// Arc distance along an edge (v0 → v1, of the given length) from a source
// that lies on it or at one of its vertices; kUnreached otherwise.
double on_edge_distance(int v0, int v1, int edge_index, double length, const SourcePoint& src, double s) {
  if (src.kind == SourceKind::kEdgePoint && src.edge == edge_index) {
    const double d = std::abs(s - src.arc);
    return v0 == v1 ? std::min(d, length - d) : d;
  }
  if (src.kind == SourceKind::kFaceVertex) {
    double d = kUnreached;
    if (v0 == src.vertex) d = std::min(d, s);
    if (v1 == src.vertex) d = std::min(d, length - s);
    return d;
  }
  return kUnreached;
}

// The side spacing of each corner chamber laid as a square grid (quads, or
// right triangles): quad_corner.h's factor for the face's interior angle at
// the vertex (the sum of its triangles' angles there, geodesic on a curved
// face). The sides are edges every face at the vertex shares the spacing
// of, so the factor applies only where all those faces agree on it.
std::vector<double> corner_side_factors(const Surface& surface, const Topology& topology,
                                        const SizingRequest& sizing, const std::vector<SourcePoint>& sources) {
  std::vector<double> factors(sources.size(), 1.0);
  std::map<int, std::vector<int>> controls_at_node;
  for (std::size_t c = 0; c < sources.size(); ++c) {
    const bool grid = sizing.element_type == ElementType::kQuad ||
                      sizing.local_controls[c].triangle_shape == TriangleShape::kRight;
    if (grid && sources[c].kind == SourceKind::kFaceVertex)
      controls_at_node[topology.vertices[sources[c].vertex].node].push_back(static_cast<int>(c));
  }
  if (controls_at_node.empty()) return factors;
  std::map<std::pair<int, int>, double> angle;  // (node, face) -> interior angle
  for (std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    for (int k = 0; k < 3; ++k) {
      if (!controls_at_node.count(tri[k])) continue;
      const Vec3 u = surface.nodes[tri[(k + 1) % 3]] - surface.nodes[tri[k]];
      const Vec3 v = surface.nodes[tri[(k + 2) % 3]] - surface.nodes[tri[k]];
      angle[{tri[k], topology.triangle_face[t]}] += std::atan2(u.cross(v).norm(), u.dot(v));
    }
  }
  for (const auto& [node, controls] : controls_at_node) {
    double factor = -1;
    for (auto it = angle.lower_bound({node, -1}); it != angle.end() && it->first.first == node; ++it) {
      const double f = plan_quad_corner(it->second).side_factor;
      factor = factor < 0 || std::abs(f - factor) < 1e-9 ? f : 1.0;
    }
    for (int c : controls) factors[c] = factor > 0 ? factor : 1.0;
  }
  return factors;
}

// The size law of one edge: every control that reaches it, with its
// distance measured along the edge where the edge carries the source (the
// paper's arc length) and straight through space otherwise. Self-contained,
// so the profile outlives the geometry it was built from. Inside R a corner
// chamber's sides take its side factor.
struct EdgeLawSet {
  int edge_index = -1, v0 = -1, v1 = -1;
  double length = 0, global_size = 0;
  std::optional<Polyline3> line;
  std::vector<EdgeSizeLaw> laws;
  std::vector<SourcePoint> sources;
  std::vector<bool> on_edge;
  std::vector<double> side_factors, radii;
  // Per law: the layered chamber's law (chamber_size_field.h), or null.
  std::vector<std::shared_ptr<const LayeredLaw>> layered;

  double size_at(double s) const {
    SizeCombiner combiner(global_size);
    for (std::size_t k = 0; k < laws.size(); ++k) {
      const double d = on_edge[k] ? on_edge_distance(v0, v1, edge_index, length, sources[k], s)
                                  : (line->point_at(s) - sources[k].position).norm();
      if (const LayeredLaw* l = layered[k].get()) {
        // The chamber's fronts along the edges at its source; its size
        // field where the zone crosses another edge.
        combiner.add(on_edge[k] ? l->boundary_spacing(d)
                                : d <= l->radius() ? l->size_inside(d) : l->beyond->size_at(d));
        continue;
      }
      const bool side = on_edge[k] && d < radii[k];
      combiner.add((side ? side_factors[k] : 1.0) * laws[k].size_at(d));
    }
    return combiner.result();
  }
};

// The layered law of every control that has layers (chamber_size_field.h), else null.
absl::StatusOr<std::vector<std::shared_ptr<const LayeredLaw>>> layered_laws(const SizingRequest& sizing,
                                                                           const std::vector<EdgeSizeLaw>& laws) {
  std::vector<std::shared_ptr<const LayeredLaw>> out(laws.size());
  for (std::size_t c = 0; c < laws.size(); ++c) {
    const LocalControl& control = sizing.local_controls[c];
    if (!has_layers(control, sizing.element_type)) continue;
    auto l = layered_law(control, laws[c], sizing.element_type);
    if (!l.ok())
      return absl::Status(l.status().code(),
                          absl::StrFormat("sizing.local_controls[%d].layers: %s", c, l.status().message()));
    out[c] = std::make_shared<const LayeredLaw>(*std::move(l));
  }
  return out;
}

}  // namespace

std::vector<SubEdge> sub_edges(int edge, const EdgeDiscretization& d) {
  std::vector<SubEdge> out;
  std::size_t first = 0;
  for (std::size_t node : d.virtual_vertex_nodes) {
    if (node <= first || node + 1 >= d.node_ids.size()) continue;
    out.push_back({edge, first, node});
    first = node;
  }
  out.push_back({edge, first, d.node_ids.size() - 1});
  return out;
}

absl::StatusOr<VirtualGeometry> build_virtual_geometry(const Surface& surface, const Topology& topology,
                                                       const std::vector<Polyline3>& lines,
                                                       const SizingRequest& sizing) {
  VirtualGeometry vg;
  BICAMERAL_ASSIGN_OR_RETURN(vg.sources, resolve_sources(surface, topology, lines, sizing.local_controls));
  for (std::size_t i = 0; i < sizing.local_controls.size(); ++i) {
    BICAMERAL_ASSIGN_OR_RETURN(EdgeSizeLaw law, law_of(sizing.local_controls[i], sizing, static_cast<int>(i)));
    vg.laws.push_back(std::move(law));
  }
  vg.side_factors = corner_side_factors(surface, topology, sizing, vg.sources);
  BICAMERAL_ASSIGN_OR_RETURN(vg.layered, layered_laws(sizing, vg.laws));
  const auto& layered = vg.layered;
  const std::size_t ne = topology.edges.size(), nc = vg.sources.size();
  std::vector<std::vector<ZoneInterval>> zones(ne);
  vg.edge_end_distance.assign(nc, std::vector<std::array<double, 2>>(ne, {kUnreached, kUnreached}));
  for (std::size_t c = 0; c < nc; ++c) {
    const SourcePoint& src = vg.sources[c];
    if (src.kind == SourceKind::kFacePoint) continue;  // its zone is a disc inside its face
    const double radius = sizing.local_controls[c].radius;
    const std::vector<double> vdist = vertex_distances(topology, lines, src, radius);
    for (std::size_t e = 0; e < ne; ++e) {
      const TopoEdge& edge = topology.edges[e];
      vg.edge_end_distance[c][e] = {vdist[edge.v0], vdist[edge.v1]};
      zone_intervals(edge, lines[e].length(), src, static_cast<int>(e), vdist, radius, zones[e]);
    }
  }

  vg.virtual_vertices.resize(ne);
  vg.profiles.resize(ne);
  vg.edge_controls.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    const double length = lines[e].length();
    std::vector<double> sources_on_edge;
    for (const SourcePoint& src : vg.sources)
      if (src.kind == SourceKind::kEdgePoint && src.edge == static_cast<int>(e)) sources_on_edge.push_back(src.arc);
    // A zone ending just short of a vertex, a source or another zone's end
    // would leave a sliver of a segment there: under half the law's size at
    // R, the zone ends at that node instead (two zones' ends 0.04 apart on
    // the corpus strip made 8-degree triangles: they meet at one point).
    const auto gap_of = [&](const SoftPoint& sp) {
      double gap = kUnreached;
      for (int c : sp.controls) gap = std::min(gap, 0.5 * vg.laws[c].chamber_size_at_radius());
      return gap;
    };
    std::vector<SoftPoint> kept;
    for (const SoftPoint& sp : soft_points_on_edge(static_cast<int>(e), length, zones[e])) {
      const double gap = gap_of(sp);
      bool near = sp.arc < gap || sp.arc > length - gap;
      for (double arc : sources_on_edge) near = near || std::abs(sp.arc - arc) < gap;
      if (near) continue;
      if (!kept.empty() && sp.arc - kept.back().arc < std::min(gap, gap_of(kept.back()))) {
        SoftPoint& last = kept.back();
        last.arc = 0.5 * (last.arc + sp.arc);
        for (int c : sp.controls)
          if (std::find(last.controls.begin(), last.controls.end(), c) == last.controls.end())
            last.controls.push_back(c);
        continue;
      }
      kept.push_back(sp);
    }
    for (const SoftPoint& sp : kept) {
      vg.soft_points.push_back(sp);
      vg.virtual_vertices[e].push_back({static_cast<int>(e), sp.arc, VirtualVertex::Kind::kSoftPoint});
    }
    for (double arc : sources_on_edge)
      vg.virtual_vertices[e].push_back({static_cast<int>(e), arc, VirtualVertex::Kind::kSource});
    std::sort(vg.virtual_vertices[e].begin(), vg.virtual_vertices[e].end(),
              [](const VirtualVertex& a, const VirtualVertex& b) { return a.arc < b.arc; });

    // The laws that reach this edge: those still finer (or coarser) than s_g
    // somewhere on it.
    EdgeSizeProfile& profile = vg.profiles[e];
    std::vector<int> reaching;
    std::vector<bool> on_edge;
    for (std::size_t c = 0; c < nc; ++c) {
      const SourcePoint& src = vg.sources[c];
      const bool touches = on_edge_distance(topology.edges[e].v0, topology.edges[e].v1, static_cast<int>(e), length,
                                            src, 0.5 * length) < kUnreached;
      const double nearest = touches ? 0.0 : lines[e].nearest(src.position).distance;
      const double reach = layered[c] ? std::max(vg.laws[c].reaches_global_at(), layered[c]->beyond->reaches_global_at())
                                      : vg.laws[c].reaches_global_at();
      if (nearest >= reach) continue;
      reaching.push_back(static_cast<int>(c));
      on_edge.push_back(touches);
      // Kinks of the law along an edge that carries its source (a layered
      // chamber's fronts: its spacing jumps there).
      std::vector<double> kinks{sizing.local_controls[c].radius, vg.laws[c].stage_two_end(),
                                vg.laws[c].reaches_global_at()};
      if (layered[c]) {
        kinks = layered[c]->fronts.radii;
        kinks.push_back(layered[c]->beyond->stage_two_end());
        kinks.push_back(layered[c]->beyond->reaches_global_at());
      }
      if (touches)
        for (double x : kinks)
          for (double s : {x, length - x, src.arc - x, src.arc + x})
            if (s > 0 && s < length) profile.kinks.push_back(s);
    }
    for (const VirtualVertex& v : vg.virtual_vertices[e]) profile.virtual_vertices.push_back(v.arc);
    vg.edge_controls[e] = reaching;
    auto set = std::make_shared<EdgeLawSet>();
    set->edge_index = static_cast<int>(e);
    set->v0 = topology.edges[e].v0;
    set->v1 = topology.edges[e].v1;
    set->length = length;
    set->global_size = sizing.global_size;
    set->line = lines[e];
    for (std::size_t k = 0; k < reaching.size(); ++k) {
      set->laws.push_back(vg.laws[reaching[k]]);
      set->sources.push_back(vg.sources[reaching[k]]);
      set->on_edge.push_back(on_edge[k]);
      set->side_factors.push_back(vg.side_factors[reaching[k]]);
      set->radii.push_back(sizing.local_controls[reaching[k]].radius);
      set->layered.push_back(layered[reaching[k]]);
    }
    profile.size = [set](double s) { return set->size_at(s); };
  }
  return vg;
}

}  // namespace bicameral
