// File: mesh_pieces.cpp
#include "core/pipeline/mesh_pieces.h"

#include <algorithm>
#include <cstdint>
#include <optional>

#include "core/chamber/lay_chambers.h"
#include "core/front/delaunay_flips.h"
#include "core/geom/polygon_area.h"
#include "core/pipeline/face_piece_geometry.h"
#include "core/smooth/flip_valence.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/parallel_within.h"
#include "core/smooth/smooth_mesh.h"

namespace bicameral {
namespace {

// Appends one piece's mesh to the face's: its loop nodes are merged points
// already, its other points are appended; chamber pair groups are renumbered
// to the face's chamber indices.
void append_piece(const FacePieces::Piece& piece, const ZonedMesh2& z, ZonedMesh2& out) {
  std::vector<int> index(z.mesh.points.size());
  for (std::size_t i = 0; i < z.mesh.points.size(); ++i) {
    if (i < piece.merged.size()) {
      index[i] = piece.merged[i];
      continue;
    }
    index[i] = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(z.mesh.points[i]);
    out.source_of_point.push_back(z.source_of_point[i]);
  }
  for (std::size_t t = 0; t < z.mesh.triangles.size(); ++t) {
    const auto& tr = z.mesh.triangles[t];
    out.mesh.triangles.push_back({index[tr[0]], index[tr[1]], index[tr[2]]});
    out.zones.push_back(z.zones[t]);
    int group = z.pair_group[t];
    if (group > 0) {
      const int chamber = (group - 1) / kLayersPerChamberGroup, layer = (group - 1) % kLayersPerChamberGroup;
      group = 1 + piece.chamber_index[chamber] * kLayersPerChamberGroup + layer;
    }
    out.pair_group.push_back(group);
    out.settle.push_back(t < z.settle.size() ? z.settle[t] : 0);
  }
}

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

// Where the pieces meet, the front of each piece ran along the chord while
// the lattice beyond it kept its own direction; the rows in between bend.
// The chord nodes and the free nodes within kRemeshRings rings of them are
// dropped and their region meshed again by the front, from the rows on
// both sides, then the new nodes and kSeamRings rings around them smoothed.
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
                                                        const std::vector<char>& removed) {
  std::vector<std::uint64_t> edges;
  for (std::size_t t = 0; t < removed.size(); ++t)
    if (removed[t])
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
  for (std::size_t t = 0; t < removed.size(); ++t)
    if (removed[t])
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

// The band's triangles replaced by a fresh front mesh of their region, the
// band's nodes dropped; the new nodes in *fresh. False (nothing changed)
// when the region is no set of domains or the front mesher fails on it.
absl::StatusOr<bool> remesh_band(ZonedMesh2& z, const std::vector<char>& frozen, std::vector<char> band,
                                 const MeshDomains& mesh_domains, const CancelToken* cancel, std::vector<char>* fresh) {
  const std::size_t n = z.mesh.points.size(), nt = z.mesh.triangles.size();
  std::vector<char> removed(nt, 0);
  std::vector<int> kept(n, 0);  // triangles a node keeps
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tr = z.mesh.triangles[t];
    removed[t] = band[tr[0]] || band[tr[1]] || band[tr[2]];
    if (!removed[t])
      for (int v : tr) ++kept[v];
  }
  // A free node all of whose neighbours are in the band goes with it.
  for (std::size_t t = 0; t < nt; ++t)
    if (removed[t])
      for (int v : z.mesh.triangles[t])
        if (kept[v] == 0 && !frozen[v]) band[v] = 1;
  std::optional<std::vector<ResidualDomain>> domains = band_domains(z, band, removed);
  if (!domains) return false;
  ZonedMesh2 scratch;  // new points are appended after the merged ones
  scratch.mesh.points.resize(n);
  scratch.source_of_point.resize(n);
  if (absl::Status s = mesh_domains(*domains, scratch); !s.ok()) {
    if (cancel != nullptr) BICAMERAL_RETURN_IF_ERROR(cancel->check());
    return false;
  }
  // Kept points in order, then the new ones.
  std::vector<int> index(scratch.mesh.points.size(), -1);
  ZonedMesh2 out;
  for (std::size_t v = 0; v < scratch.mesh.points.size(); ++v) {
    if (v < n && band[v]) continue;
    index[v] = static_cast<int>(out.mesh.points.size());
    out.mesh.points.push_back(v < n ? z.mesh.points[v] : scratch.mesh.points[v]);
    out.source_of_point.push_back(v < n ? z.source_of_point[v] : -1);
  }
  auto keep = [&](const std::array<int, 3>& t, Zone zone, int group, char settle) {
    out.mesh.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
    out.zones.push_back(zone), out.pair_group.push_back(group), out.settle.push_back(settle);
  };
  for (std::size_t t = 0; t < nt; ++t)
    if (!removed[t]) keep(z.mesh.triangles[t], z.zones[t], z.pair_group[t], z.settle[t]);
  for (std::size_t t = 0; t < scratch.mesh.triangles.size(); ++t)
    keep(scratch.mesh.triangles[t], scratch.zones[t], scratch.pair_group[t], 0);
  fresh->assign(out.mesh.points.size(), 0);
  for (std::size_t v = n; v < index.size(); ++v) (*fresh)[index[v]] = 1;
  z = std::move(out);
  return true;
}

// The seams as the mesher treats any residual mesh (mesh_planar_domain.cpp):
// smoothing, Delaunay flips, flips towards regular valence, smoothing again,
// the compass search, on the band's triangles; the band's free nodes move
// (never loop nodes, chamber nodes or sources); each node's size is the mean
// length of its edges.
constexpr double kValenceFlipFloorDeg = 35.0;

absl::Status smooth_band(ZonedMesh2& z, const std::vector<char>& frozen, const std::vector<char>& band, int passes,
                         const CancelToken* cancel) {
  const std::size_t n = z.mesh.points.size();
  // The band's triangles and every node they use, renumbered.
  TriMesh2 local;
  std::vector<int> local_of(n, -1), merged, merged_triangle;
  for (std::size_t ti = 0; ti < z.mesh.triangles.size(); ++ti) {
    const auto& t = z.mesh.triangles[ti];
    if (!band[t[0]] && !band[t[1]] && !band[t[2]]) continue;
    std::array<int, 3> lt;
    for (int k = 0; k < 3; ++k) {
      if (local_of[t[k]] < 0) {
        local_of[t[k]] = static_cast<int>(merged.size());
        merged.push_back(t[k]);
        local.points.push_back(z.mesh.points[t[k]]);
      }
      lt[k] = local_of[t[k]];
    }
    local.triangles.push_back(lt);
    merged_triangle.push_back(static_cast<int>(ti));
  }
  std::vector<bool> fixed(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) fixed[i] = frozen[merged[i]] || !band[merged[i]];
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

}  // namespace

absl::StatusOr<ZonedMesh2> mesh_pieces(const FaceLoops& loops, const FacePieces& pieces, const MeshPart& mesh_part,
                                       const MeshDomains& mesh_domains, int seam_passes,
                                       const CancelToken* cancel) {
  const int count = static_cast<int>(pieces.pieces.size());
  std::vector<absl::StatusOr<ZonedMesh2>> meshes(count, absl::UnknownError("not meshed"));
  parallel_within(count, [&](int i) {
    // Once cancelled, a piece not yet begun is skipped rather than begun.
    if (cancel != nullptr) {
      if (absl::Status s = cancel->check(); !s.ok()) {
        meshes[i] = s;
        return;
      }
    }
    meshes[i] = mesh_part(pieces.pieces[i].loops, pieces.pieces[i].chambers);
  });
  for (const auto& m : meshes)
    if (!m.ok()) return m.status();
  ZonedMesh2 out;
  out.mesh.points.assign(loops.domain.points.begin(), loops.domain.points.begin() + loops.boundary_nodes);
  out.mesh.points.insert(out.mesh.points.end(), pieces.chord_points.begin(), pieces.chord_points.end());
  out.source_of_point.assign(out.mesh.points.size(), -1);
  for (int i = 0; i < count; ++i) append_piece(pieces.pieces[i], *meshes[i], out);
  if (seam_passes > 0) {
    const int loop_nodes = static_cast<int>(loops.boundary_nodes);
    std::vector<char> frozen = frozen_nodes(out, loop_nodes);
    std::vector<char> seeds(out.mesh.points.size(), 0);
    for (std::size_t k = 0; k < pieces.chord_points.size(); ++k) seeds[loops.boundary_nodes + k] = 1;
    std::vector<char> fresh;
    const std::vector<char> band = grow_band(out, frozen, seeds, kRemeshRings);
    BICAMERAL_ASSIGN_OR_RETURN(const bool remeshed, remesh_band(out, frozen, band, mesh_domains, cancel, &fresh));
    if (remeshed) {
      frozen = frozen_nodes(out, loop_nodes);
      seeds = std::move(fresh);
    }
    BICAMERAL_RETURN_IF_ERROR(smooth_band(out, frozen, grow_band(out, frozen, seeds, kSeamRings), seam_passes, cancel));
  }
  return out;
}

}  // namespace bicameral
