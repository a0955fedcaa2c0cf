// File: template_patterns.h
// Internal to core/chamber: the rays a chamber template is laid out on, and
// the three patterns that fill the sectors between them.
//
// A chamber is split around its source S into m sectors by m + 1 rays (an
// interior chamber's rays close: ray m is ray 0). Ray r has one point per
// front k = 1, 2, ...: on a boundary side that point is the k-th boundary
// node from the source (past the zone's last node it is extrapolated along
// the boundary and marked forbidden); on an interior ray it lies at the
// front's radius, at an angle shared out evenly between the sides.
//   * triangle lattice: front k is the polygon through the ray points, each
//     sector's chord cut into k equal pieces; between fronts k-1 and k the
//     sector holds 2k - 1 triangles similar to (S, ray_r(1), ray_r+1(1)),
//     so with 60° sectors and even spacing they are equilateral;
//   * rows: front k gets n_k nodes spread by arc length over the same
//     polygon (or a circle, for interior chambers), n_k chosen for the best
//     strip; consecutive fronts are zipped by the better of two diagonals;
//   * square grid: 90° sectors of cells split along the diagonal that points
//     away from S (right isosceles triangles, eight around an interior S);
//     in a sector far from 90° the grid is mapped in polar coordinates;
//   * polar rings (graded quad chambers): an even number of rays through
//     every front, each ring of cells two triangles per cell, the core four
//     kites about S (polar_patterns.cpp).
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/local_chamber.h"
#include "core/geom/min_angle.h"
#include "core/sizing/chamber_layers.h"

namespace bicameral {

class ChamberRays {
 public:
  // Edge-based chambers: sectors between side_b (ray 0) and side_a (ray m).
  ChamberRays(const LocalChamber& chamber, const std::vector<Vec2>& domain_points, int sectors);
  // Interior chambers: m rays at the given front radii, ray 0 along `direction`.
  ChamberRays(const LocalChamber& chamber, int sectors, std::vector<double> radii);

  int sectors() const { return sectors_; }
  bool closed() const { return closed_; }
  const Vec2& source() const { return source_; }
  // The face point at the source (edge-based), else -1.
  int center_point() const { return closed_ ? -1 : chamber_->source_point; }
  // The point of ray r on front k (k >= 1); r in [0, sectors()].
  Vec2 point(int r, int k) const;
  // The point a share u in [0, 1] of the way round front k from ray 0 to
  // ray sectors() (edge-based chambers).
  Vec2 point_at(double u, int k) const;
  // The face point at ray r, front k, if there is one (a boundary node), else -1.
  int domain_point(int r, int k) const;
  // True where ray r, front k is past the end of a boundary side.
  bool forbidden(int r, int k) const;
  // Fronts the pattern should lay so that the zone of radius R is covered.
  int fronts_to_cover(double radius) const;
  // The interior angle at the source between ray 0 and ray m (2π if closed).
  double opening() const { return opening_; }

 private:
  const std::vector<int>* side(int r) const;
  Vec2 side_point(const std::vector<int>& side, int k) const;

  Vec2 source_;
  int sectors_ = 1;
  bool closed_ = false;
  double opening_ = 0;
  double theta0_ = 0;
  std::vector<double> radii_;  // interior: radius of front k (index k - 1)
  const LocalChamber* chamber_ = nullptr;
  const std::vector<Vec2>* points_ = nullptr;
};

// Adds the node of ray r, front k to the template (its face point, or a new
// node, forbidden past a side's end).
int add_ray_node(const ChamberRays& rays, int r, int k, ChamberTemplate& out);

absl::StatusOr<ChamberTemplate> triangle_lattice_pattern(const ChamberRays& rays, int fronts);
// polar: the quadrant's grid mapped in polar coordinates (quad_corner.h),
// else the affine grid of the sides. paired: each cell's two triangles are
// partners (TemplateTriangle::partner), for chambers that become quads.
absl::StatusOr<ChamberTemplate> square_grid_pattern(const ChamberRays& rays, int fronts, bool polar = false,
                                                    bool paired = false);
// An odd ring count of quads about a face point (LocalChamber::centred_cells):
// square cells along the chamber's direction, the central one centred on
// the source, layer k the ring of cells max(|a|, |b|) = k - 1; edges[k] is
// the distance of ring k + 1's outer side from the source (half a cell for
// the central one). Each cell's halves are partners. No triangle uses the
// source (center = -1): the quad split puts the central cell's centre, its
// 2 x 2 seed, there.
absl::StatusOr<ChamberTemplate> centred_square_grid_pattern(const LocalChamber& chamber,
                                                            const std::vector<double>& edges);

// A square zone over a grid of square cells: the cells of the first
// `layers` layers (the grid's own square, which follows the sides of a
// boundary source), as the template's in_zone.
void zone_by_layer(ChamberTemplate& t, int layers);

// sizes[k - 1]: node spacing along front k.
absl::StatusOr<ChamberTemplate> rows_pattern(const ChamberRays& rays, const std::vector<double>& sizes, int fronts);

// Layers too thick for one row each about a boundary source
// (chamber_fronts): rays about kStaggeredRayDeg apart, an even count; the
// even rays (the sides among them) carry the fronts, the odd ones a node
// between each two fronts, so every strip between two rays is a zigzag of
// near-equilateral triangles; inside r_1 a core of kStaggeredCoreFronts
// fronts zipped to the first.
absl::StatusOr<ChamberTemplate> staggered_rays_pattern(const LocalChamber& chamber,
                                                       const std::vector<Vec2>& domain_points);
inline constexpr double kStaggeredRayDeg = 15.0;

// Layers too thick for one row each (chamber_layers.h): a hexagonal core
// in layer 1, then the plan's rows of one node count.
absl::StatusOr<ChamberTemplate> polar_rows_pattern(const LocalChamber& chamber, const ChamberLayers& layers,
                                                   const PolarRowsPlan& plan);
// rays: closed, an even sector count (polar_cells_per_turn), the layer radii.
absl::StatusOr<ChamberTemplate> polar_rings_pattern(const ChamberRays& rays, int fronts);

// Bound on the triangles of one template (ResourceExhausted beyond it).
inline constexpr std::size_t kMaxTemplateTriangles = 8'000'000;

}  // namespace bicameral
