// File: seam_band.cpp
#include "core/pipeline/seam_band.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>

#include "core/front/delaunay_flips.h"
#include "core/geom/polygon_area.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/face_piece_geometry.h"
#include "core/pipeline/parallel_within.h"
#include "core/smooth/flip_valence.h"
#include "core/smooth/smooth_mesh.h"

namespace bicameral {
namespace {

// Each node's size as the mean length of its edges.
std::vector<double> edge_sizes(const TriMesh2& m) {
  std::vector<double> sizes(m.points.size(), 0.0);
  std::vector<int> edges(m.points.size(), 0);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double len = (m.points[a] - m.points[b]).norm();
      sizes[a] += len, sizes[b] += len, ++edges[a], ++edges[b];
    }
  for (std::size_t i = 0; i < sizes.size(); ++i) sizes[i] = edges[i] > 0 ? sizes[i] / edges[i] : 1.0;
  return sizes;
}

// The band (seam_band.h): the chord nodes and the free nodes within
// kRemeshRings rings of them are meshed again; the new nodes and kSeamRings
// rings around them are smoothed.
constexpr int kRemeshRings = 3;
constexpr int kSeamRings = 2;

// Nodes no seam step moves: the face's loop nodes, chamber nodes, sources.
std::vector<char> frozen_nodes(const ZonedMesh2& z, int loop_nodes) {
  std::vector<char> frozen(z.mesh.points.size(), 0);
  for (int v = 0; v < loop_nodes; ++v) frozen[v] = 1;
  for (std::size_t t = 0; t < z.mesh.triangles.size(); ++t)
    if (z.zones[t] == Zone::kChamber)
      for (int v : z.mesh.triangles[t]) frozen[v] = 1;
  for (std::size_t v = 0; v < frozen.size(); ++v)
    if (z.source_of_point[v] >= 0) frozen[v] = 1;
  return frozen;
}

// The seed nodes and the free nodes within `rings` rings of them.
std::vector<char> grow_band(const ZonedMesh2& z, const std::vector<char>& frozen, std::vector<char> band, int rings) {
  for (int ring = 0; ring < rings; ++ring) {
    std::vector<char> grown = band;
    for (const auto& t : z.mesh.triangles)
      if (band[t[0]] || band[t[1]] || band[t[2]])
        for (int v : t) grown[v] = grown[v] || !frozen[v];
    band.swap(grown);
  }
  return band;
}

std::uint64_t directed(int a, int b) { return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b); }

// The region of the band's triangles (those with a band node) as planar
// domains over the nodes around it: the boundary half-edges (no band
// triangle on their other side) chained into loops, each counter-clockwise
// loop with the clockwise ones inside it. None when a node has two boundary
// half-edges out (a pinch) or a node of the band's triangles outside the
// band is on no loop (a source the band would swallow).
std::optional<std::vector<ResidualDomain>> band_domains(const ZonedMesh2& z, const std::vector<char>& band,
                                                        const std::vector<int>& removed) {
  std::vector<std::uint64_t> edges;
  for (int t : removed)
    for (int k = 0; k < 3; ++k) edges.push_back(directed(z.mesh.triangles[t][k], z.mesh.triangles[t][(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int, int>> next;  // (from, to), sorted by from
  for (std::uint64_t e : edges) {
    const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
    if (!std::binary_search(edges.begin(), edges.end(), directed(b, a))) next.emplace_back(a, b);
  }
  std::sort(next.begin(), next.end());
  for (std::size_t i = 0; i + 1 < next.size(); ++i)
    if (next[i].first == next[i + 1].first) return std::nullopt;
  auto successor = [&](int a) {
    auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(a, -1));
    return it != next.end() && it->first == a ? it->second : -1;
  };
  std::vector<std::vector<int>> loops;
  std::vector<char> on_loop(z.mesh.points.size(), 0);
  for (const auto& [start, unused] : next) {
    if (on_loop[start]) continue;
    std::vector<int> loop;
    int v = start;
    while (v >= 0 && !on_loop[v]) on_loop[v] = 1, loop.push_back(v), v = successor(v);
    if (v != start || band[start]) return std::nullopt;
    loops.push_back(std::move(loop));
  }
  for (int t : removed)
    for (int v : z.mesh.triangles[t])
      if (!band[v] && !on_loop[v]) return std::nullopt;
  std::vector<double> area(loops.size());
  std::vector<int> outer;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    area[l] = loop_signed_area(z.mesh.points, loops[l]);
    if (area[l] > 0) outer.push_back(static_cast<int>(l));
  }
  std::vector<std::vector<int>> members(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (area[l] > 0) continue;
    int best = -1;
    for (int o : outer)
      if (inside_loop(z.mesh.points, loops[o], z.mesh.points[loops[l][0]]) && (best < 0 || area[o] < area[best]))
        best = o;
    if (best < 0) return std::nullopt;
    members[best].push_back(static_cast<int>(l));
  }
  std::vector<ResidualDomain> domains;
  for (int o : outer) {
    ResidualDomain d;
    members[o].insert(members[o].begin(), o);
    for (int l : members[o]) {
      std::vector<int> local;
      for (int v : loops[l]) {
        local.push_back(static_cast<int>(d.point_index.size()));
        d.point_index.push_back(v);
        d.domain.points.push_back(z.mesh.points[v]);
      }
      d.domain.loops.push_back(std::move(local));
    }
    domains.push_back(std::move(d));
  }
  return domains;
}

// The band is re-meshed and smoothed cell by cell, so that it runs on every
// core: square cells of kBandCellEdges times the band's mean edge, coloured
// by the parity of their column and row. Cells of one colour are a cell
// apart, so their regions share no node and no triangle and are done at the
// same time; colour after colour, each on the mesh the last one left. The
// cells depend on the mesh only, so the result does not depend on the
// thread count. Done as one region, the band of a ten-million-element face
// took a third of its wall time on one core.
constexpr double kBandCellEdges = 40;
constexpr int kCellColours = 4;

struct BandCells {
  struct Cell {
    std::int64_t row, column;
    bool operator<(const Cell& o) const { return row != o.row ? row < o.row : column < o.column; }
    bool operator==(const Cell& o) const { return row == o.row && column == o.column; }
    bool operator!=(const Cell& o) const { return !(*this == o); }
    // Parity of column and row (two's complement: -1 is odd), so that
    // neighbouring cells, left of the origin too, differ.
    int colour() const { return static_cast<int>((column & 1) + 2 * (row & 1)); }
  };
  Vec2 origin = Vec2::Zero();
  double side = 1;
  Cell of(const Vec2& p) const {
    return {static_cast<std::int64_t>(std::floor((p.y() - origin.y()) / side)),
            static_cast<std::int64_t>(std::floor((p.x() - origin.x()) / side))};
  }
};

// Cells over the band's triangles (those with a band node).
BandCells band_cells(const ZonedMesh2& z, const std::vector<char>& band) {
  BandCells c;
  double length = 0, longest = 0;
  std::size_t edges = 0;
  bool first = true;
  for (const auto& t : z.mesh.triangles) {
    if (!band[t[0]] && !band[t[1]] && !band[t[2]]) continue;
    for (int k = 0; k < 3; ++k) {
      const Vec2& p = z.mesh.points[t[k]];
      c.origin = first ? p : Vec2(c.origin.cwiseMin(p));
      first = false;
      const double l = (p - z.mesh.points[t[(k + 1) % 3]]).norm();
      length += l, longest = std::max(longest, l);
      ++edges;
    }
  }
  // At least kMinCellLongest of the longest edge: a cell's triangles and
  // their neighbours never reach the next cell of its colour.
  constexpr double kMinCellLongest = 4;
  if (edges > 0 && length > 0)
    c.side = std::max(kBandCellEdges * length / static_cast<double>(edges), kMinCellLongest * longest);
  return c;
}

Vec2 centroid(const ZonedMesh2& z, const std::array<int, 3>& t) {
  return (z.mesh.points[t[0]] + z.mesh.points[t[1]] + z.mesh.points[t[2]]) / 3.0;
}

// (cell, item) pairs grouped by cell: the cells in order, each one's items
// ascending.
std::vector<std::vector<int>> group_by_cell(std::vector<std::pair<BandCells::Cell, int>> items) {
  std::sort(items.begin(), items.end());
  std::vector<std::vector<int>> groups;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i == 0 || items[i].first != items[i - 1].first) groups.emplace_back();
    groups.back().push_back(items[i].second);
  }
  return groups;
}

// One colour of the band re-meshed: the triangles with a pending node whose
// centroid lies in a cell of that colour are replaced, cell by cell, by a
// fresh front mesh of their region; the free nodes all of whose triangles
// go with them are dropped (a pending node on a cell's border stays, as a
// loop node). A cell whose region is no set of domains, or on which the
// front mesher fails, stays as it was. Nothing is renumbered: new nodes are
// appended (`pending`, `fresh` and `dead` grow with them), the dropped ones
// and the freed slots left dead for compact_band, so that the face mesh is
// copied once for all colours.
// What the colours of the band re-mesh leave dead in place: dropped nodes,
// freed triangle slots; and which nodes are frozen (loop, chamber and
// source nodes; new nodes never are).
struct BandDead {
  std::vector<char> points, triangles, frozen;
};

absl::Status remesh_colour(ZonedMesh2& z, BandDead& dead, const BandCells& cells, int colour,
                           const MeshDomains& mesh_domains, const CancelToken* cancel, std::vector<char>& pending,
                           std::vector<char>& fresh) {
  const std::vector<char>& frozen = dead.frozen;
  const std::size_t n = z.mesh.points.size(), nt = z.mesh.triangles.size();
  // (cell, triangle) of the triangles this colour replaces, by cell.
  std::vector<std::pair<BandCells::Cell, int>> by_cell;
  std::vector<char> removed(nt, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tr = z.mesh.triangles[t];
    if (dead.triangles[t] || (!pending[tr[0]] && !pending[tr[1]] && !pending[tr[2]])) continue;
    const BandCells::Cell cell = cells.of(centroid(z, tr));
    if (cell.colour() != colour) continue;
    removed[t] = 1;
    by_cell.emplace_back(cell, static_cast<int>(t));
  }
  if (by_cell.empty()) return absl::OkStatus();
  const std::vector<std::vector<int>> in_cell = group_by_cell(std::move(by_cell));
  std::vector<int> kept(n, 0);  // triangles a node keeps
  for (std::size_t t = 0; t < nt; ++t)
    if (!removed[t] && !dead.triangles[t])
      for (int v : z.mesh.triangles[t]) ++kept[v];
  std::vector<char> drop(n, 0);
  for (std::size_t t = 0; t < nt; ++t)
    if (removed[t])
      for (int v : z.mesh.triangles[t]) drop[v] = kept[v] == 0 && !frozen[v];
  // Each cell on its own: its triangles, its domains, its mesh.
  const int count = static_cast<int>(in_cell.size());
  std::vector<ZonedMesh2> scratch(count);
  std::vector<std::vector<int>> loop_nodes(count);  // the face's index of each scratch loop node
  std::vector<char> meshed(count, 0);
  parallel_within(count, [&](int c) {
    std::optional<std::vector<ResidualDomain>> domains = band_domains(z, drop, in_cell[c]);
    if (!domains) return;
    // The scratch numbers the cell's loop nodes first, its new points after them.
    for (ResidualDomain& d : *domains)
      for (int& v : d.point_index) {
        loop_nodes[c].push_back(v);
        v = static_cast<int>(loop_nodes[c].size()) - 1;
      }
    scratch[c].mesh.points.resize(loop_nodes[c].size());
    scratch[c].source_of_point.resize(loop_nodes[c].size());
    meshed[c] = mesh_domains(*domains, scratch[c]).ok();
  });
  if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
  // A cell left as it was keeps its triangles and its nodes.
  for (int c = 0; c < count; ++c) {
    if (meshed[c]) continue;
    for (int t : in_cell[c]) {
      removed[t] = 0;
      for (int v : z.mesh.triangles[t]) drop[v] = 0;
    }
  }
  // In place: each cell's new points appended, its triangles into the
  // freed slots (in order, then appended); the dropped nodes and the slots
  // left over are marked dead until compact_band takes them out.
  std::vector<int> slots;
  for (std::size_t t = 0; t < nt; ++t)
    if (removed[t]) slots.push_back(static_cast<int>(t));
  std::size_t next_slot = 0;
  for (int c = 0; c < count; ++c) {
    if (!meshed[c]) continue;
    const ZonedMesh2& m = scratch[c];
    const std::size_t loops = loop_nodes[c].size();
    std::vector<int> at(m.mesh.points.size(), -1);
    for (std::size_t v = 0; v < loops; ++v) at[v] = loop_nodes[c][v];
    for (std::size_t v = loops; v < m.mesh.points.size(); ++v) {
      at[v] = static_cast<int>(z.mesh.points.size());
      z.mesh.points.push_back(m.mesh.points[v]);
      z.source_of_point.push_back(-1);
      for (std::vector<char>* flags : {&pending, &dead.points, &dead.frozen}) flags->push_back(0);
      fresh.push_back(1);
    }
    for (std::size_t k = 0; k < m.mesh.triangles.size(); ++k) {
      const auto& t = m.mesh.triangles[k];
      const std::array<int, 3> mapped{at[t[0]], at[t[1]], at[t[2]]};
      if (next_slot < slots.size()) {
        const int slot = slots[next_slot++];
        z.mesh.triangles[slot] = mapped;
        z.zones[slot] = m.zones[k], z.pair_group[slot] = m.pair_group[k], z.settle[slot] = 0;
        removed[slot] = 0;
      } else {
        z.mesh.triangles.push_back(mapped);
        z.zones.push_back(m.zones[k]), z.pair_group.push_back(m.pair_group[k]), z.settle.push_back(0);
        dead.triangles.push_back(0);
      }
    }
  }
  for (std::size_t t = 0; t < nt; ++t)
    if (removed[t]) dead.triangles[t] = 1;
  for (std::size_t v = 0; v < n; ++v)
    if (drop[v]) dead.points[v] = 1;
  return absl::OkStatus();
}

// Takes the dead points and triangles out of the face mesh, keeping the
// order of the others; `pending` and `fresh` follow.
void compact_band(ZonedMesh2& z, const BandDead& dead, std::vector<char>& pending, std::vector<char>& fresh) {
  std::vector<int> index(z.mesh.points.size(), -1);
  std::size_t live = 0;
  for (std::size_t v = 0; v < index.size(); ++v) {
    if (dead.points[v]) continue;
    index[v] = static_cast<int>(live);
    z.mesh.points[live] = z.mesh.points[v];
    z.source_of_point[live] = z.source_of_point[v];
    pending[live] = pending[v];
    fresh[live] = fresh[v];
    ++live;
  }
  for (auto* flags : {&pending, &fresh}) flags->resize(live);
  z.mesh.points.resize(live);
  z.source_of_point.resize(live);
  std::size_t kept = 0;
  for (std::size_t t = 0; t < z.mesh.triangles.size(); ++t) {
    if (dead.triangles[t]) continue;
    const auto& tr = z.mesh.triangles[t];
    z.mesh.triangles[kept] = {index[tr[0]], index[tr[1]], index[tr[2]]};
    z.zones[kept] = z.zones[t], z.pair_group[kept] = z.pair_group[t], z.settle[kept] = z.settle[t];
    ++kept;
  }
  z.mesh.triangles.resize(kept);
  z.zones.resize(kept), z.pair_group.resize(kept), z.settle.resize(kept);
}

// The seams as the mesher treats any residual mesh (mesh_planar_domain.cpp):
// smoothing, Delaunay flips, flips towards regular valence, smoothing again,
// the compass search, on the band's triangles; the band's free nodes move
// (never loop nodes, chamber nodes or sources); each node's size is the mean
// length of its edges.
constexpr double kValenceFlipFloorDeg = 35.0;

absl::Status smooth_band(ZonedMesh2& z, const std::vector<int>& triangles, const std::function<bool(int)>& moves,
                         int passes, const CancelToken* cancel) {
  // The triangles and every node they use, renumbered.
  std::vector<int> merged;
  for (int t : triangles)
    for (int v : z.mesh.triangles[t]) merged.push_back(v);
  std::sort(merged.begin(), merged.end());
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  auto local_of = [&](int v) { return static_cast<int>(std::lower_bound(merged.begin(), merged.end(), v) - merged.begin()); };
  TriMesh2 local;
  for (int v : merged) local.points.push_back(z.mesh.points[v]);
  const std::vector<int>& merged_triangle = triangles;
  for (int t : triangles) {
    const auto& tr = z.mesh.triangles[t];
    local.triangles.push_back({local_of(tr[0]), local_of(tr[1]), local_of(tr[2])});
  }
  std::vector<bool> fixed(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) fixed[i] = !moves(merged[i]);
  const UniformSizeField2 unused(1.0);  // every size is known
  std::vector<double> sizes = edge_sizes(local);
  BICAMERAL_RETURN_IF_ERROR(smooth_mesh(local, fixed, unused, passes, cancel, true, &sizes));
  BICAMERAL_RETURN_IF_ERROR(flip_to_delaunay(local, fixed, cancel));
  const std::vector<bool> flipped = flip_towards_regular_valence(local, fixed, kValenceFlipFloorDeg);
  std::vector<bool> still(merged.size(), true);
  for (const auto& t : local.triangles)
    if (flipped[t[0]] || flipped[t[1]] || flipped[t[2]])
      for (int v : t) still[v] = fixed[v];
  sizes = edge_sizes(local);
  BICAMERAL_RETURN_IF_ERROR(smooth_mesh(local, still, unused, passes, cancel, true, &sizes));
  BICAMERAL_RETURN_IF_ERROR(polish_bad_triangles(local, fixed, 2, cancel));
  for (std::size_t i = 0; i < merged.size(); ++i) z.mesh.points[merged[i]] = local.points[i];
  for (std::size_t t = 0; t < local.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) z.mesh.triangles[merged_triangle[t]][k] = merged[local.triangles[t][k]];
  return absl::OkStatus();
}

// The band's free nodes in the cells of one colour smoothed (smooth_band),
// cell by cell at the same time: a cell's triangles (those with a node it
// moves) and its nodes are a cell away from any other cell's of the colour.
absl::Status smooth_colour(ZonedMesh2& z, const std::vector<char>& frozen, const std::vector<char>& band,
                           const BandCells& cells, int colour, int passes, const CancelToken* cancel) {
  // The cell (its rank among the cells) of each node it moves, -1 for the others.
  std::vector<std::pair<BandCells::Cell, int>> by_cell;
  for (std::size_t v = 0; v < band.size(); ++v) {
    if (!band[v] || frozen[v]) continue;
    const BandCells::Cell cell = cells.of(z.mesh.points[v]);
    if (cell.colour() == colour) by_cell.emplace_back(cell, static_cast<int>(v));
  }
  const std::vector<std::vector<int>> nodes_in_cell = group_by_cell(std::move(by_cell));
  const int count = static_cast<int>(nodes_in_cell.size());
  std::vector<int> cell_of(band.size(), -1);
  for (int c = 0; c < count; ++c)
    for (int v : nodes_in_cell[c]) cell_of[v] = c;
  std::vector<std::vector<int>> in_cell(count);
  for (std::size_t t = 0; t < z.mesh.triangles.size(); ++t)
    for (int v : z.mesh.triangles[t])
      if (cell_of[v] >= 0) {
        in_cell[cell_of[v]].push_back(static_cast<int>(t));
        break;  // all its moving nodes are in that one cell
      }
  std::vector<absl::Status> status(count);
  parallel_within(count, [&](int c) {
    status[c] = smooth_band(z, in_cell[c], [&](int v) { return cell_of[v] == c; }, passes, cancel);
  });
  for (const absl::Status& st : status) BICAMERAL_RETURN_IF_ERROR(st);
  return absl::OkStatus();
}

}  // namespace

absl::Status remesh_seam_band(ZonedMesh2& z, int loop_nodes, const std::vector<char>& seeds,
                              const MeshDomains& mesh_domains, int seam_passes, const CancelToken* cancel) {
  std::vector<char> frozen = frozen_nodes(z, loop_nodes);
  std::vector<char> pending = grow_band(z, frozen, seeds, kRemeshRings);
  const BandCells cells = band_cells(z, pending);
  std::vector<char> fresh(z.mesh.points.size(), 0);
  BandDead dead{std::vector<char>(z.mesh.points.size(), 0), std::vector<char>(z.mesh.triangles.size(), 0),
                frozen};
  for (int colour = 0; colour < kCellColours; ++colour)
    BICAMERAL_RETURN_IF_ERROR(remesh_colour(z, dead, cells, colour, mesh_domains, cancel, pending, fresh));
  compact_band(z, dead, pending, fresh);
  // The new nodes seed the smoothing, and the band's nodes left in place
  // (on cells' borders, in cells that stayed).
  for (std::size_t v = 0; v < fresh.size(); ++v) fresh[v] = fresh[v] || pending[v];
  frozen = frozen_nodes(z, loop_nodes);
  const std::vector<char> band = grow_band(z, frozen, fresh, kSeamRings);
  for (int colour = 0; colour < kCellColours; ++colour)
    BICAMERAL_RETURN_IF_ERROR(smooth_colour(z, frozen, band, cells, colour, seam_passes, cancel));
  return absl::OkStatus();
}

}  // namespace bicameral
