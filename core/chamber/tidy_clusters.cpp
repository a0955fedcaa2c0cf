// File: tidy_clusters.cpp
// Clean truncation of the chamber clusters (cluster_state.h): after the
// advance, a cluster must be a set of triangles whose free edges form simple
// loops, so that the residual domain is a valid set of loops.
#include <algorithm>
#include <deque>
#include <unordered_map>

#include "absl/container/flat_hash_map.h"
#include "core/chamber/cluster_state.h"
#include "core/chamber/template_patterns.h"
#include "core/geom/predicates.h"

namespace bicameral {
namespace {

std::uint64_t pair_key(std::int64_t a, std::int64_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
}

// Edge key → number of kept triangles of chamber c using it.
absl::flat_hash_map<std::uint64_t, int> edge_use(const ClusterState& s, int c) {
  absl::flat_hash_map<std::uint64_t, int> use;
  for (std::size_t t = 0; t < s.kept[c].size(); ++t) {
    if (!s.kept[c][t]) continue;
    const IdTriangle g = s.triangle(c, static_cast<int>(t));
    for (int k = 0; k < 3; ++k) ++use[pair_key(g[k].id, g[(k + 1) % 3].id)];
  }
  return use;
}

// A template triangle all of whose nodes are kept already and that closes a
// notch (two of its edges shared with kept triangles): keeping it adds no
// node and removes a 60° gap the residual would fill with one triangle.
bool fill_notches(ClusterState& s) {
  bool changed = false;
  for (std::size_t c = 0; c < s.kept.size(); ++c) {
    const int ci = static_cast<int>(c);
    const auto use = edge_use(s, ci);
    absl::flat_hash_map<std::int64_t, int> nodes;
    for (std::size_t t = 0; t < s.kept[c].size(); ++t)
      if (s.kept[c][t])
        for (const IdPoint& p : s.triangle(ci, static_cast<int>(t))) ++nodes[p.id];
    for (std::size_t t = 0; t < s.kept[c].size(); ++t) {
      const int ti = static_cast<int>(t);
      if (s.kept[c][t] || s.uses_forbidden(ci, ti)) continue;
      const IdTriangle g = s.triangle(ci, ti);
      int shared = 0;
      bool all_nodes = true;
      for (int k = 0; k < 3; ++k) {
        all_nodes = all_nodes && nodes.count(g[k].id);
        auto it = use.find(pair_key(g[k].id, g[(k + 1) % 3].id));
        shared += it != use.end() && it->second == 1;
      }
      if (!all_nodes || shared < 2) continue;
      if (orient2d(g[0].p, g[1].p, g[2].p) != Orientation::kPositive) continue;
      if (min_angle_deg(g[0].p, g[1].p, g[2].p) < s.min_angle[c]) continue;
      if (!s.clear_of_boundary(ci, g) || !s.clear_of_kept(ci, g)) continue;
      s.keep(ci, ti);
      changed = true;
    }
  }
  return changed;
}

struct Fan {
  std::vector<std::array<int, 2>> triangles;  // (chamber, triangle)
  int last_layer = 0;
  bool outside = false;  // holds the outside of the face (a boundary node's wedge)
};

// Splits the kept triangles around node v into fans; with the outside of the
// face (for a boundary node) as one more wedge. More than one fan: a pinch.
std::vector<Fan> fans_at(const ClusterState& s, std::int64_t v, const std::vector<std::array<int, 2>>& around) {
  // Link edge a → b of each triangle (v, a, b) (counter-clockwise around v).
  std::unordered_map<std::int64_t, std::pair<std::int64_t, int>> next;  // a → (b, index in around or -1)
  for (std::size_t i = 0; i < around.size(); ++i) {
    const IdTriangle g = s.triangle(around[i][0], around[i][1]);
    for (int k = 0; k < 3; ++k)
      if (g[k].id == v) next[g[(k + 1) % 3].id] = {g[(k + 2) % 3].id, static_cast<int>(i)};
  }
  const bool boundary = v < static_cast<std::int64_t>(s.loop_next.size()) && s.loop_next[v] >= 0;
  if (boundary) next[s.loop_prev[v]] = {s.loop_next[v], -1};  // the outside of the face
  std::unordered_map<std::int64_t, int> is_end;
  for (const auto& [a, bi] : next) ++is_end[bi.first];
  std::vector<Fan> fans;
  std::unordered_map<std::int64_t, char> seen;
  auto walk = [&](std::int64_t start) {
    Fan fan;
    std::int64_t a = start;
    for (std::size_t guard = 0; guard <= next.size(); ++guard) {
      auto it = next.find(a);
      if (it == next.end() || seen[a]) break;
      seen[a] = 1;
      if (it->second.second >= 0) {
        const auto& tr = around[it->second.second];
        fan.triangles.push_back(tr);
        fan.last_layer = std::max(fan.last_layer, s.templates[tr[0]].triangles[tr[1]].layer);
      } else {
        fan.outside = true;
      }
      a = it->second.first;
    }
    fans.push_back(std::move(fan));
  };
  for (const auto& [a, bi] : next)
    if (!is_end.count(a)) walk(a);
  for (const auto& [a, bi] : next)
    if (!seen[a]) walk(a);  // closed cycles
  return fans;
}

// Whether the kept triangles `tris` around node v (with the outside of the
// face, for a boundary node) certainly form one fan, as fans_at would find:
// their link edges a → b have distinct tails and make one chain or one
// cycle. False when unsure (fans_at decides then).
bool one_fan(const ClusterState& s, std::int64_t v, const std::array<int, 2>* tris, std::size_t count,
             std::vector<std::array<std::int64_t, 2>>& links) {
  links.clear();
  for (std::size_t i = 0; i < count; ++i) {
    const IdTriangle g = s.triangle(tris[i][0], tris[i][1]);
    for (int k = 0; k < 3; ++k)
      if (g[k].id == v) links.push_back({g[(k + 1) % 3].id, g[(k + 2) % 3].id});
  }
  if (v < static_cast<std::int64_t>(s.loop_next.size()) && s.loop_next[v] >= 0)
    links.push_back({s.loop_prev[v], s.loop_next[v]});
  const std::size_t n = links.size();
  auto find = [&](std::int64_t a) -> std::size_t {
    for (std::size_t i = 0; i < n; ++i)
      if (links[i][0] == a) return i;
    return n;
  };
  std::size_t start = 0, starts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      if (links[j][0] == links[i][0]) return false;
    bool is_end = false;
    for (std::size_t j = 0; j < n; ++j) is_end = is_end || links[j][1] == links[i][0];
    if (!is_end) start = i, ++starts;
  }
  if (starts > 1 || n == 0) return false;
  // Follow the links from the chain's start (or, for cycles only, from the
  // first link); a walk longer than n links ran into a cycle: unsure.
  std::size_t visited = 0, i = start;
  do {
    if (++visited > n) return false;
    i = find(links[i][1]);
  } while (i < n && (starts == 1 || i != start));
  return visited == n && (starts == 1 ? i == n : i == start);
}

// True if some node of the kept triangles may be a pinch (one_fan fails).
bool may_have_pinches(const ClusterState& s) {
  std::vector<std::pair<std::int64_t, std::array<int, 2>>> at;
  for (std::size_t c = 0; c < s.kept.size(); ++c)
    for (std::size_t t = 0; t < s.kept[c].size(); ++t)
      if (s.kept[c][t])
        for (const IdPoint& p : s.triangle(static_cast<int>(c), static_cast<int>(t)))
          at.push_back({p.id, {static_cast<int>(c), static_cast<int>(t)}});
  std::sort(at.begin(), at.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<std::array<int, 2>> tris;
  std::vector<std::array<std::int64_t, 2>> links;
  for (std::size_t i = 0; i < at.size();) {
    std::size_t j = i;
    tris.clear();
    for (; j < at.size() && at[j].first == at[i].first; ++j) tris.push_back(at[j].second);
    if (!one_fan(s, at[i].first, tris.data(), tris.size(), links)) return true;
    i = j;
  }
  return false;
}

// Removes the smallest fan at every pinch node. @return whether anything changed.
bool remove_pinches(ClusterState& s) {
  if (!may_have_pinches(s)) return false;
  std::unordered_map<std::int64_t, std::vector<std::array<int, 2>>> around;
  for (std::size_t c = 0; c < s.kept.size(); ++c)
    for (std::size_t t = 0; t < s.kept[c].size(); ++t)
      if (s.kept[c][t])
        for (const IdPoint& p : s.triangle(static_cast<int>(c), static_cast<int>(t)))
          around[p.id].push_back({static_cast<int>(c), static_cast<int>(t)});
  bool changed = false;
  for (const auto& [v, tris] : around) {
    std::vector<Fan> fans = fans_at(s, v, tris);
    if (fans.size() < 2) continue;
    // At a boundary node the fan holding the outside of the face stays (a
    // chamber that touches the boundary only at this node would pinch the
    // residual there); elsewhere the fan with the most triangles (earliest
    // layers first on ties).
    std::size_t keep = 0;
    for (std::size_t f = 1; f < fans.size(); ++f)
      if (!fans[keep].outside &&
          (fans[f].outside || fans[f].triangles.size() > fans[keep].triangles.size() ||
           (fans[f].triangles.size() == fans[keep].triangles.size() && fans[f].last_layer < fans[keep].last_layer)))
        keep = f;
    for (std::size_t f = 0; f < fans.size(); ++f)
      if (f != keep)
        for (const auto& [c, t] : fans[f].triangles)
          if (s.kept[c][t]) s.kept[c][t] = 0, changed = true;
  }
  return changed;
}

// Drops the triangles no longer reachable (by shared edges) from the
// triangles at each chamber's source (or its first layer).
bool drop_unreachable(ClusterState& s) {
  bool changed = false;
  for (std::size_t c = 0; c < s.kept.size(); ++c) {
    const int ci = static_cast<int>(c);
    // (edge key, triangle) of the kept triangles, by key.
    std::vector<std::pair<std::uint64_t, int>> by_edge;
    std::deque<int> queue;
    for (std::size_t t = 0; t < s.kept[c].size(); ++t) {
      if (!s.kept[c][t]) continue;
      const auto& tt = s.templates[c].triangles[t];
      for (int k = 0; k < 3; ++k) {
        by_edge.push_back({pair_key(s.id(ci, tt.nodes[k]), s.id(ci, tt.nodes[(k + 1) % 3])), static_cast<int>(t)});
        const int center = s.templates[c].center;  // -1: the first layer is the source's (centred cells)
        if (center >= 0 ? tt.nodes[k] == center : tt.layer == 1) queue.push_back(static_cast<int>(t));
      }
    }
    std::sort(by_edge.begin(), by_edge.end());
    std::vector<char> reached(s.kept[c].size(), 0);
    while (!queue.empty()) {
      const int t = queue.front();
      queue.pop_front();
      if (reached[t]) continue;
      reached[t] = 1;
      const auto& tt = s.templates[c].triangles[t];
      for (int k = 0; k < 3; ++k) {
        const std::uint64_t key = pair_key(s.id(ci, tt.nodes[k]), s.id(ci, tt.nodes[(k + 1) % 3]));
        auto it = std::lower_bound(by_edge.begin(), by_edge.end(), std::make_pair(key, -1));
        for (; it != by_edge.end() && it->first == key; ++it)
          if (!reached[it->second]) queue.push_back(it->second);
      }
    }
    for (std::size_t t = 0; t < s.kept[c].size(); ++t)
      if (s.kept[c][t] && !reached[t]) s.kept[c][t] = 0, changed = true;
  }
  return changed;
}

// Drops a kept half of a quad cell whose partner is not kept (after a pinch
// or a notch took one half): a lone half would split into three poor quads.
bool drop_lone_halves(ClusterState& s) {
  bool changed = false;
  for (std::size_t c = 0; c < s.kept.size(); ++c)
    for (std::size_t t = 0; t < s.kept[c].size(); ++t) {
      const int partner = s.templates[c].triangles[t].partner;
      if (s.kept[c][t] && partner >= 0 && !s.kept[c][partner]) s.kept[c][t] = 0, changed = true;
    }
  return changed;
}

}  // namespace

void tidy_clusters(ClusterState& s) {
  for (int pass = 0; pass < 2 && fill_notches(s); ++pass) {
  }
  // Each round removes triangles, so the rounds end; the cap is a guard.
  std::size_t total = 0;
  for (const auto& k : s.kept) total += k.size();
  for (std::size_t round = 0; round <= total; ++round) {
    const bool pinched = remove_pinches(s);
    const bool halves = drop_lone_halves(s);
    const bool cut = drop_unreachable(s);
    if (!pinched && !halves && !cut) break;
  }
  s.rebuild_kept_grid();
}

}  // namespace bicameral
