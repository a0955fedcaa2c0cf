// File: grow_chambers.cpp
// Layer-by-layer advance of a face's chambers (see grow_chambers.h) and the
// shared checks of cluster_state.h.
#include "core/chamber/grow_chambers.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <unordered_map>

#include "absl/container/flat_hash_set.h"
#include "core/chamber/cluster_state.h"
#include "core/chamber/template_patterns.h"
#include "core/geom/predicates.h"
#include "core/sizing/chamber_layers.h"
#include "core/sizing/element_sizes.h"

namespace bicameral {
namespace {

std::uint64_t pair_key(std::int64_t a, std::int64_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
}

// The cell of the search grids: the finest chamber size of the face.
double grid_cell(const std::vector<LocalChamber>& chambers) {
  double cell = INFINITY;
  for (const LocalChamber& c : chambers) cell = std::min(cell, 2 * c.size);
  return std::isfinite(cell) && cell > 0 ? cell : 1.0;
}

Box2 box_of(const IdTriangle& t) { return Box2::of({t[0].p, t[1].p, t[2].p}); }

}  // namespace

ClusterState::ClusterState(const PlanarDomain& d, const std::vector<LocalChamber>& ch,
                           const std::vector<ChamberTemplate>& tp, double factor)
    : domain(d), chambers(ch), templates(tp), clearance_factor(factor), segment_grid(grid_cell(ch)),
      kept_grid(grid_cell(ch)) {
  std::int64_t next = static_cast<std::int64_t>(d.points.size());
  for (const ChamberTemplate& t : tp) {
    offset.push_back(next);
    next += static_cast<std::int64_t>(t.nodes.size());
    kept.emplace_back(t.triangles.size(), 0);
  }
  for (std::size_t c = 0; c < tp.size(); ++c)
    for (std::size_t t = 0; t < tp[c].triangles.size(); ++t)
      largest_size = std::max(largest_size, size_of(triangle(static_cast<int>(c), static_cast<int>(t))));
  loop_prev.assign(d.points.size(), -1);
  loop_next.assign(d.points.size(), -1);
  for (const auto& loop : d.loops)
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const int a = loop[i], b = loop[(i + 1) % loop.size()];
      loop_next[a] = b, loop_prev[b] = a;
      segment_grid.insert(static_cast<int>(segments.size()), Box2::of({d.points[a], d.points[b]}));
      segments.push_back({a, b});
    }
  // The smallest angle a kept triangle may have: kMinChamberAngleDeg, or
  // less where the corner itself is sharper (its first triangle holds it).
  for (std::size_t c = 0; c < ch.size(); ++c) {
    double opening = 360;
    if (ch[c].source_point >= 0 && !ch[c].side_a.empty() && !ch[c].side_b.empty()) {
      const Vec2 a = d.points[ch[c].side_a[0]] - d.points[ch[c].source_point];
      const Vec2 b = d.points[ch[c].side_b[0]] - d.points[ch[c].source_point];
      double angle = std::atan2(b.x() * a.y() - b.y() * a.x(), b.dot(a)) * 180 / M_PI;
      opening = angle < 0 ? angle + 360 : angle;
    }
    min_angle.push_back(opening < kSharpCornerDeg ? std::min(kSharpCornerFloorDeg, 0.9 * opening) : kMinChamberAngleDeg);
  }
  own_.resize(ch.size());
  for (std::size_t c = 0; c < ch.size(); ++c) {
    if (ch[c].source_point < 0) continue;
    std::vector<int> chain(ch[c].side_a.rbegin(), ch[c].side_a.rend());
    chain.push_back(ch[c].source_point);
    chain.insert(chain.end(), ch[c].side_b.begin(), ch[c].side_b.end());
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) own_[c].insert(pair_key(chain[i], chain[i + 1]));
  }
}

IdTriangle ClusterState::triangle(int c, int t) const {
  const TemplateTriangle& tt = templates[c].triangles[t];
  IdTriangle out;
  for (int k = 0; k < 3; ++k) out[k] = {templates[c].nodes[tt.nodes[k]].point, id(c, tt.nodes[k])};
  return out;
}

double ClusterState::size_of(const IdTriangle& t) const {
  return ((t[0].p - t[1].p).norm() + (t[1].p - t[2].p).norm() + (t[2].p - t[0].p).norm()) / 3;
}

bool ClusterState::uses_forbidden(int c, int t) const {
  for (int n : templates[c].triangles[t].nodes)
    if (templates[c].nodes[n].forbidden) return true;
  return false;
}

bool in_chamber_zone(const LocalChamber& chamber, const Vec2& centroid) {
  const Vec2 d = centroid - chamber.source;
  const double limit = chamber.zone_radius() * (1 + 1e-9);
  if (chamber.shape != ChamberShape::kSquare) return d.norm() <= limit;
  const Vec2 u = chamber.direction, v(-u.y(), u.x());
  return std::abs(d.dot(u)) <= limit && std::abs(d.dot(v)) <= limit;
}

bool ClusterState::in_zone(int c, int t, const IdTriangle& g) const {
  const std::vector<char>& decided = templates[c].in_zone;
  if (!decided.empty()) return decided[t] != 0;
  return in_chamber_zone(chambers[c], (g[0].p + g[1].p + g[2].p) / 3);
}

bool ClusterState::coarser_than_finer_law(int c, const IdTriangle& g) const {
  // Graded layers are laid as asked: their rings grow on purpose, and a
  // ring cut by another's law would leave cells the quad split cannot pair.
  if (grow == nullptr || !grow->finer_size || graded_layers(chambers[c].layer_function, chambers[c].end_size))
    return false;
  return grow->finer_size(chambers[c].control, (g[0].p + g[1].p + g[2].p) / 3) < grow->finer_share * size_of(g);
}

bool ClusterState::own_segment(int c, int a, int b) const { return own_[c].count(pair_key(a, b)) > 0; }

bool ClusterState::clear_of_boundary(int c, const IdTriangle& t, const IdTriangle* partner) const {
  // A quad chamber's cell (two partner triangles) splits into 2 x 2 quads,
  // which are what the residual meets: their size sets the gap (the cell's
  // own size dropped an edge point's outer polar cells against the
  // boundary's second segment beyond R, spaced for the quads).
  const bool split = partner != nullptr && chambers[c].quad_cells;
  const double size = size_of(t) / (split ? kQuadTriangleFactor : 1.0);
  const Box2 box = box_of(t);
  // A segment matters within clearance × max(size, its length); long
  // segments are found through their own boxes, which the grid holds.
  segment_grid.query(box.grown(clearance_factor * size), &found_);
  for (int s : found_) {
    const auto [a, b] = segments[s];
    const IdPoint pa{domain.points[a], a}, pb{domain.points[b], b};
    const double clearance = clearance_factor * std::max(size, (pb.p - pa.p).norm());
    // A segment at a node of the triangle's cell partner touches the cell
    // already: only crossing is checked (a diagonal passes 0.71 of a side
    // from the cell's own boundary corner).
    const auto in_partner = [&](int id) {
      return partner != nullptr && std::any_of(partner->begin(), partner->end(), [&](const IdPoint& q) { return q.id == id; });
    };
    const bool cell_node = in_partner(a) || in_partner(b);
    if (conflicts_with_segment(t, pa, pb, clearance, own_segment(c, a, b) || cell_node)) return false;
  }
  return true;
}

bool ClusterState::clear_of_kept(int c, const IdTriangle& t) const {
  const double size = size_of(t);
  const Box2 box = box_of(t);
  // Neighbours up to a few sizes away; their own size may be larger.
  kept_grid.query(box.grown(clearance_factor * std::max(size, largest_size)), &found_);
  for (int k : found_) {
    const auto [d, u] = kept_list[k];
    if (!kept[d][u]) continue;
    const IdTriangle other = triangle(d, u);
    const Box2 other_box = box_of(other);
    if (d == c) {
      // The chamber's own triangles: sharing nodes is the pattern, area
      // never (interiors can overlap only where their boxes' do).
      if (box.interiors_meet(other_box) && overlaps_triangle(t, other)) return false;
      continue;
    }
    // Boxes apart by well over the clearance: no conflict (the exact tests
    // below would find none; the margin covers their rounding).
    const double clearance = clearance_factor * std::max(size, size_of(other));
    if (box.gap(other_box) > 1.01 * clearance) continue;
    if (conflicts_with_triangle(t, other, clearance)) return false;
  }
  return true;
}

void ClusterState::keep(int c, int t) {
  kept[c][t] = 1;
  kept_grid.insert(static_cast<int>(kept_list.size()), box_of(triangle(c, t)));
  kept_list.push_back({c, t});
}

void ClusterState::rebuild_kept_grid() {
  kept_grid = SpatialGrid(grid_cell(chambers));
  kept_list.clear();
  for (std::size_t c = 0; c < kept.size(); ++c)
    for (std::size_t t = 0; t < kept[c].size(); ++t)
      if (kept[c][t]) {
        kept_grid.insert(static_cast<int>(kept_list.size()), box_of(triangle(c, t)));
        kept_list.push_back({static_cast<int>(c), static_cast<int>(t)});
      }
}

namespace {

struct Proposal {
  int chamber, triangle;
  IdTriangle geometry;
  bool dropped = false;
};

// Layer-k proposals of every active chamber that pass the single-chamber checks.
std::vector<Proposal> proposals(const ClusterState& s, const std::vector<std::vector<std::vector<int>>>& by_layer,
                                const std::vector<char>& active, int k) {
  std::vector<Proposal> out;
  for (std::size_t c = 0; c < by_layer.size(); ++c) {
    if (!active[c] || k >= static_cast<int>(by_layer[c].size())) continue;
    for (int t : by_layer[c][k]) {
      const int ci = static_cast<int>(c);
      if (s.uses_forbidden(ci, t)) continue;
      const IdTriangle g = s.triangle(ci, t);
      if (orient2d(g[0].p, g[1].p, g[2].p) != Orientation::kPositive) continue;
      if (min_angle_deg(g[0].p, g[1].p, g[2].p) < s.min_angle[c]) continue;  // never a sliver
      const int partner = s.templates[ci].triangles[t].partner;
      const IdTriangle cell = s.triangle(ci, partner >= 0 ? partner : t);
      if (!s.in_zone(ci, t, g) || s.coarser_than_finer_law(ci, g) ||
          !s.clear_of_boundary(ci, g, partner >= 0 ? &cell : nullptr) || !s.clear_of_kept(ci, g))
        continue;
      out.push_back({ci, t, g});
    }
  }
  return out;
}

// Two chambers' proposals that would meet: the advance stops there for both.
void drop_meeting_proposals(const ClusterState& s, std::vector<Proposal>& props) {
  if (props.empty()) return;
  SpatialGrid grid(grid_cell(s.chambers));
  for (std::size_t i = 0; i < props.size(); ++i) grid.insert(static_cast<int>(i), box_of(props[i].geometry));
  for (std::size_t i = 0; i < props.size(); ++i) {
    const double size = s.size_of(props[i].geometry);
    for (int j : grid.query(box_of(props[i].geometry).grown(s.clearance_factor * std::max(size, s.largest_size)))) {
      if (j <= static_cast<int>(i) || props[j].chamber == props[i].chamber) continue;
      const double clearance = s.clearance_factor * std::max(size, s.size_of(props[j].geometry));
      if (conflicts_with_triangle(props[i].geometry, props[j].geometry, clearance))
        props[i].dropped = props[j].dropped = true;
    }
  }
}

// A cell's half whose partner is not proposed (or was dropped) is dropped
// too: the quad face would split a lone half into three poor quads.
void drop_lone_halves(const ClusterState& s, std::vector<Proposal>& props) {
  auto key = [](int chamber, int triangle) {
    return (static_cast<std::uint64_t>(chamber) << 32) | static_cast<std::uint32_t>(triangle);
  };
  std::unordered_set<std::uint64_t> alive;
  for (const Proposal& p : props)
    if (!p.dropped) alive.insert(key(p.chamber, p.triangle));
  for (Proposal& p : props) {
    const int partner = s.templates[p.chamber].triangles[p.triangle].partner;
    if (!p.dropped && partner >= 0 && !alive.count(key(p.chamber, partner))) p.dropped = true;
  }
}

// Keeps the proposals connected to what each chamber kept (edge-adjacent,
// or at the source in the first layer). @return per chamber: kept any.
std::vector<char> keep_connected(ClusterState& s, std::vector<Proposal>& props,
                                 std::vector<absl::flat_hash_set<std::uint64_t>>& edges) {
  std::vector<char> any(s.chambers.size(), 0);
  std::vector<std::pair<std::uint64_t, int>> by_edge;  // (edge key, proposal), sorted
  std::deque<int> queue;
  for (std::size_t i = 0; i < props.size(); ++i) {
    if (props[i].dropped) continue;
    const Proposal& p = props[i];
    const auto& tt = s.templates[p.chamber].triangles[p.triangle];
    bool seed = false;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t e = pair_key(p.geometry[k].id, p.geometry[(k + 1) % 3].id);
      by_edge.push_back({e, static_cast<int>(i)});
      seed = seed || edges[p.chamber].count(e) > 0;
      // A template without a source node (centred cells) starts from its first layer.
      const int center = s.templates[p.chamber].center;
      seed = seed || (center >= 0 ? tt.nodes[k] == center : tt.layer == 1);
    }
    if (seed) queue.push_back(static_cast<int>(i));
  }
  std::sort(by_edge.begin(), by_edge.end());
  std::vector<char> done(props.size(), 0);
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    if (done[i]) continue;
    done[i] = 1;
    const Proposal& p = props[i];
    s.keep(p.chamber, p.triangle);
    any[p.chamber] = 1;
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t e = pair_key(p.geometry[k].id, p.geometry[(k + 1) % 3].id);
      edges[p.chamber].insert(e);
      auto it = std::lower_bound(by_edge.begin(), by_edge.end(), std::make_pair(e, -1));
      for (; it != by_edge.end() && it->first == e; ++it)
        if (!done[it->second] && props[it->second].chamber == p.chamber) queue.push_back(it->second);
    }
  }
  return any;
}

ChamberMesh assemble(const ClusterState& s) {
  ChamberMesh out;
  out.domain_points = static_cast<int>(s.domain.points.size());
  out.points = s.domain.points;
  std::unordered_map<std::int64_t, int> index;
  for (std::size_t c = 0; c < s.kept.size(); ++c)
    for (std::size_t t = 0; t < s.kept[c].size(); ++t) {
      if (!s.kept[c][t]) continue;
      const int ci = static_cast<int>(c);
      const auto& tt = s.templates[c].triangles[t];
      std::array<int, 3> tri;
      for (int k = 0; k < 3; ++k) {
        const int node = tt.nodes[k];
        const std::int64_t id = s.id(ci, node);
        if (id < out.domain_points) {
          tri[k] = static_cast<int>(id);
          continue;
        }
        auto [it, fresh] = index.emplace(id, static_cast<int>(out.points.size()));
        if (fresh) {
          out.points.push_back(s.templates[c].nodes[node].point);
          const bool source = node == s.templates[c].center && s.chambers[c].kind == SourceKind::kFacePoint;
          out.source_of_node.push_back(source ? s.chambers[c].control : -1);
        }
        tri[k] = it->second;
      }
      out.triangles.push_back(tri);
      out.chamber_of.push_back(ci);
      out.layer_of.push_back(tt.layer);
    }
  return out;
}

}  // namespace

absl::StatusOr<ChamberMesh> grow_chambers(const PlanarDomain& domain, const std::vector<LocalChamber>& chambers,
                                          const std::vector<ChamberTemplate>& templates, const GrowOptions& options,
                                          const CancelToken* cancel) {
  if (chambers.size() != templates.size())
    return absl::InvalidArgumentError("grow_chambers: one template per chamber is needed");
  ClusterState state(domain, chambers, templates, options.clearance_factor);
  state.grow = &options;
  // Template triangles by layer, per chamber.
  std::vector<std::vector<std::vector<int>>> by_layer(chambers.size());
  int last = 0;
  for (std::size_t c = 0; c < templates.size(); ++c) {
    const int layers = std::min(templates[c].layers, kMaxChamberLayers);
    by_layer[c].resize(layers + 1);
    for (std::size_t t = 0; t < templates[c].triangles.size(); ++t) {
      const int k = templates[c].triangles[t].layer;
      if (k >= 1 && k <= layers) by_layer[c][k].push_back(static_cast<int>(t));
    }
    last = std::max(last, layers);
  }
  std::vector<char> active(chambers.size(), 1);
  std::vector<absl::flat_hash_set<std::uint64_t>> edges(chambers.size());
  for (int k = 1; k <= last; ++k) {
    if (cancel) {
      if (absl::Status st = cancel->check(); !st.ok()) return st;
    }
    std::vector<Proposal> props = proposals(state, by_layer, active, k);
    drop_meeting_proposals(state, props);
    drop_lone_halves(state, props);
    const std::vector<char> any = keep_connected(state, props, edges);
    bool still = false;
    for (std::size_t c = 0; c < chambers.size(); ++c) {
      if (k >= static_cast<int>(by_layer[c].size()) - 1 || !any[c]) active[c] = 0;
      still = still || active[c];
    }
    if (!still) break;
  }
  tidy_clusters(state);
  return assemble(state);
}

}  // namespace bicameral
