// File: cluster_state.h
// Internal to core/chamber: the chambers of one face while they advance —
// which template triangles each chamber has kept so far — and the checks
// every kept triangle must pass (zone, boundary, other chambers).
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/chamber/chamber_clearance.h"
#include "core/chamber/grow_chambers.h"
#include "core/chamber/local_chamber.h"
#include "core/mesh/planar_domain.h"

namespace bicameral {

// No chamber triangle is kept with a smaller angle than this (a sharper
// corner lowers it to 0.9 × its own angle): where a template is strained
// that far, the residual mesher does better. Above it relaxation evens a
// strained triangle out, while one dropped inside a chamber leaves a hole
// of one triangle that the residual cannot improve.
inline constexpr double kMinChamberAngleDeg = 20.0;
// Corners sharper than kSharpCornerDeg keep the floor of
// min(kSharpCornerFloorDeg, 0.9 × their angle): their strips are slivers.
inline constexpr double kSharpCornerDeg = 45.0;
inline constexpr double kSharpCornerFloorDeg = 25.0;

struct ClusterState {
  ClusterState(const PlanarDomain& domain, const std::vector<LocalChamber>& chambers,
               const std::vector<ChamberTemplate>& templates, double clearance_factor);

  const PlanarDomain& domain;
  const std::vector<LocalChamber>& chambers;
  const std::vector<ChamberTemplate>& templates;
  double clearance_factor;
  const GrowOptions* grow = nullptr;  // the finer laws (GrowOptions::finer_size), if any
  double largest_size = 0;  // of any template triangle: bounds every clearance
  std::vector<double> min_angle;  // [chamber] smallest angle (degrees) a kept triangle may have

  // Global node id: a face point keeps its index; template node j of
  // chamber c is offset[c] + j (>= domain.points.size()).
  std::vector<std::int64_t> offset;
  std::vector<std::vector<char>> kept;  // [chamber][template triangle]
  // Boundary segments (loop[i] → loop[i + 1]) and a grid over them.
  std::vector<std::array<int, 2>> segments;
  SpatialGrid segment_grid;
  // Loop neighbours of each face point (-1 for points no loop uses).
  std::vector<int> loop_prev, loop_next;
  // Kept triangles as (chamber, triangle) and a grid over them.
  std::vector<std::array<int, 2>> kept_list;
  SpatialGrid kept_grid;

  std::int64_t id(int c, int node) const {
    const int dp = templates[c].nodes[node].domain_point;
    return dp >= 0 ? dp : offset[c] + node;
  }
  IdTriangle triangle(int c, int t) const;
  double size_of(const IdTriangle& t) const;  // mean edge length
  bool uses_forbidden(int c, int t) const;
  bool in_zone(int c, int t, const IdTriangle& g) const;  // template triangle t of chamber c, at g
  // Another control asks for less than grow->finer_share × g's size at its centroid.
  bool coarser_than_finer_law(int c, const IdTriangle& g) const;
  // The segment a→b is part of chamber c's own loop segment.
  bool own_segment(int c, int a, int b) const;
  bool clear_of_boundary(int c, const IdTriangle& t, const IdTriangle* partner = nullptr) const;
  // Clear of other chambers' kept triangles, and overlapping none of its own.
  bool clear_of_kept(int c, const IdTriangle& t) const;
  void keep(int c, int t);
  void rebuild_kept_grid();

 private:
  std::vector<std::unordered_set<std::uint64_t>> own_;  // [chamber] keys of own segments
  mutable std::vector<int> found_;                       // grid query results, reused
};

// Ties between chambers and holes in their clusters: fills one-triangle
// notches, removes pinch nodes (where the kept triangles around a node, with
// the outside of the face, form more than one fan, so that no simple loop
// could bound the residual) and drops what is cut off from the source.
void tidy_clusters(ClusterState& state);

}  // namespace bicameral
