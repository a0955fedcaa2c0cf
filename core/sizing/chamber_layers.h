// File: chamber_layers.h
// Where the fronts of a face-interior chamber stand after each advance (the
// layer radii) and how far apart the nodes are along each front, from the
// control's layer thickness function and chamber size function g(r).
//
// Layer k (k = 1..N) lies between radii r_{k-1} and r_k (r_0 = 0, the
// source) and has thickness t_k = r_k - r_{k-1}; r_N = R unless explicit
// radii end earlier.
//   constant     t_k = R / N                       (N = round(R / s_l) by default)
//   ramp         t_k ~ s + (e - s)·u               u = (k - 1) / (N - 1)
//   sinusoidal   t_k ~ s + (e - s)·(1 - cos(pi·u)) / 2
//   parabolic    t_k ~ s + (e - s)·u²
//   fibonacci    t_k = R·F_k / (F_1 + ... + F_N)   F = 1, 1, 2, 3, 5, 8, ... (the paper's eq. 8:
//                                                  R = 10, N = 6 gives radii 0.5, 1, 2, 3.5, 6, 10)
//   explicit     the given radii
// For ramp, sinusoidal and parabolic, s = s_l and e = g(R) when a linear
// chamber size function is given, else e = 3·s_l (the thickness triples
// across the chamber); the profile is scaled so that the layers fill R
// exactly.
//
// The node spacing along front k is 1.2 × the geometric mean of the
// thicknesses of the two layers it separates (1.2·sqrt(t_k·t_{k+1}),
// 1.2·t_N for the last): the base-to-height ratio of both layers' triangles
// then stays in the range where all their angles are >= 50° (see
// chamber_layers.cpp), for thickness ratios up to about 1.8. A constant
// layer function with a linear g(r) makes the layers g / 1.2 thick, so
// that the spacing along each front is g.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "core/mesh/sizing_request.h"

namespace bicameral {

// What a chamber's layers are asked of, in the units it is laid in.
struct LayerRequest {
  double radius = 0;    // R
  double size = 0;      // s_l
  double end_size = 0;  // g(R) for a linear chamber size function; 0 = constant g = s_l
  LayerFunction function = LayerFunction::kConstant;
  int count = 0;               // 0 = as many as fit
  std::vector<double> radii;   // kExplicit
};

struct ChamberLayers {
  std::vector<double> radii;  // #N increasing front radii r_1..r_N (chart units)
  std::vector<double> sizes;  // #N node spacing along front k
};

// Upper bound on the layers of one chamber: no input may make the advance
// loop run longer than this.
inline constexpr int kMaxChamberLayers = 100000;

// @return the layers; InvalidArgument for a radius or size that is not
//         finite and positive, explicit radii that are not increasing within
//         (0, R]; ResourceExhausted when more than kMaxChamberLayers layers
//         would be needed.
absl::StatusOr<ChamberLayers> chamber_layers(const LayerRequest& request);

// Layers graded by a layer function or a chamber size function g(r), as
// opposed to the even lattice of s_l (or R / N).
inline bool graded_layers(LayerFunction function, double end_size) {
  return function != LayerFunction::kConstant || end_size > 0;
}

// The layers a face lays for a face-point control, in model units: a quad
// face lays its chambers at twice the size (each cell splits into 2 x 2
// quads), so its s_l and g(R) are doubled, as mesh_face does.
absl::StatusOr<ChamberLayers> control_layers(const LocalControl& control, ElementType element);

// Graded quad chambers lay their layers as polar rings of kPolarQuadSectors
// cells (template_patterns.h), each cell split into 2 x 2 quads: the quads
// of layer k >= 2 have a tangential side 2π·r / (2·sectors) at its fronts
// r = r_{k-1}, r_k and a radial side t_k / 2. That fits layers that thicken
// about as fast as they widen (Fibonacci), not a ramp out to a large R,
// whose outer quads would be several times wider than thick, nor one layer
// spanning a radius ratio of 4. Twelve cells round a face point: a
// Fibonacci ring's quads measured by their mid-lines stay within 1.5 of
// square (issue 21's near-ideal); eight left its outer rings at 1.55-1.77.
inline constexpr int kPolarQuadSectors = 12;
// Eight cells per turn: at a corner, in proportion to its angle (a
// 90-degree corner takes two cells of 45 degrees: three of 30 would leave
// half a kite, four of 22.5 are too narrow for Fibonacci's second layer),
// and about face and edge points whose layers twelve do not fit. An edge
// point's half turn otherwise takes six cells of 30 degrees, as a face
// point's turn takes twelve (four of 45 degrees there: 86 % near-ideal).
inline constexpr int kWideCellsPerTurn = 8;
// Bound on aspect and 1 / aspect at a ring's fronts: 2.1 takes Fibonacci of
// any length (its outer front tends to 2π / (16·(1 - 1/φ)/2) = 2.06 with 8
// cells per turn, 1.37 with 12).
inline constexpr double kPolarQuadMaxAspect = 2.1;

// OK when every ring's quads, at both of its fronts, are within
// kPolarQuadMaxAspect of square; else Unimplemented naming the layer and
// the aspect it would have. A ring of `sectors` cells spanning `opening`
// (2π about a face point; a boundary source's interior angle, with
// polar_ring_sectors of it) has quads opening·r / (2·sectors) wide.
absl::Status check_polar_quad_fit(const ChamberLayers& layers, double opening = 2 * M_PI,
                                  int sectors = kPolarQuadSectors);

// The cells a full turn of polar rings has about a source of this kind:
// kWideCellsPerTurn at a corner; elsewhere kPolarQuadSectors where the
// layers fit it (check_polar_quad_fit), else kWideCellsPerTurn (twelve
// narrow cells refuse some layers eight still fit: a thick second layer).
int polar_cells_per_turn(SourceKind kind, const ChamberLayers& layers);

// The cell count of a polar ring about a boundary source of interior angle
// `opening`: cells_per_turn (polar_cells_per_turn) in proportion, even (the
// core's kites take two cells each), at least 2.
int polar_ring_sectors(double opening, int cells_per_turn);

// Triangle chambers whose layers thicken about as fast as their radius
// (Fibonacci: radius ratios 2, 2, 1.75, 1.71, 1.67 per layer) cannot be one
// row of fair triangles per layer: between two staggered circles of n nodes
// the smallest angle stays under 50° for ratios above about 1.35. Such
// layers are laid as rows: each layer k >= 2 split into rows of ratio at
// most kMaxRowRatio, every row a circle of the same n nodes (staggered
// rows of one count are similar triangles; a change of count is a seam),
// inside layer 1 a hexagonal lattice of core_rings rings.
inline constexpr double kMaxRowRatio = 1.35;

struct PolarRowsPlan {
  std::vector<double> rows;  // radii of the rows beyond layer 1, increasing, ending at r_N
  std::vector<int> layer;    // #rows: the layer (2..N) each row closes
  int nodes = 0;             // n, per row
  int core_rings = 0;        // hexagonal rings inside r_1 (6·k nodes on ring k)
};

// @return the plan when at least half of the layers beyond the first are
//         thicker than kMaxRowRatio allows (two layers are enough: a ramp
//         of two layers 1 : 3 thick is no row each), or nullopt: the
//         one-row-per-layer fronts of `sizes` stand, and always for even
//         layers (constant:N), which are a lattice.
std::optional<PolarRowsPlan> polar_rows_plan(const ChamberLayers& layers);

// The node spacing of a polar-rows chamber at distance d from its source:
// the core lattice's r_1 / core_rings inside r_1, 2π·d / n beyond.
double polar_rows_spacing(const PolarRowsPlan& plan, const ChamberLayers& layers, double d);

// The fronts a layered chamber about a boundary source lays, as distances
// from its source, and the node spacing along each: its fronts meet the
// boundary at the boundary's nodes (the boundary stage places them there,
// chamber_size_field.h), so the layers and the edges agree.
//   * square cells (right triangles; quads, at twice their size): one front
//     per layer, spaced as a polar ring's cells;
//   * equilateral triangles: one front per layer; layers too thick for one
//     row (those polar_rows_plan splits about a face point) are laid as
//     staggered rays (template_patterns.h): a core of kStaggeredCoreFronts
//     even fronts inside r_1, then every layer split geometrically into
//     steps of about kStaggeredStep, the first step past the core
//     kStaggeredSeamStep (the seam's triangles stay >= 50°).
struct ChamberFronts {
  std::vector<double> radii;    // increasing, the last one r_N
  std::vector<double> spacing;  // #radii: node spacing along each front
  // The gap between the fronts around distance d (d in (0, r_N]): the
  // boundary's node spacing there.
  double gap_at(double d) const;
};
// cells_per_turn: of polar rings (square cells), polar_cells_per_turn.
ChamberFronts chamber_fronts(const ChamberLayers& layers, bool square_cells, int cells_per_turn = kPolarQuadSectors);

// Staggered rays (see above and template_patterns.h): with rays 15° apart,
// zigzag strips between fronts of ratio 1.27-1.40 keep every angle >= 50°.
inline constexpr int kStaggeredCoreFronts = 2;
inline constexpr double kStaggeredStep = 1.36;
inline constexpr double kStaggeredSeamStep = 1.516;
// True when chamber_fronts lays these layers as staggered rays.
bool staggered_fronts(const ChamberLayers& layers);

}  // namespace bicameral
