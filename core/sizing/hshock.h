// File: hshock.h
// H-shock gradation limiting (Borouchaki, Hecht, Frey, "Mesh gradation
// control", IJNME 43, 1998; DESIGN.md §4) on the edge graph of a background
// mesh: the sizes at the vertices are reduced, never raised, until every edge
// has an H-shock <= beta.
//
// Along an edge AB the size varies geometrically, h(t) = h_A (h_B/h_A)^t, so
//   metric length  l_AB = |AB| (h_A − h_B) / (h_A h_B ln(h_A/h_B))  (|AB|/h_A if equal)
//   H-shock        c_AB = max(h_B/h_A, h_A/h_B)^(1/l_AB).
// With h_A the smaller size, r = h_B/h_A and t = ln r:
//   ln c_AB = (h_A/|AB|) · ψ(t),   ψ(t) = t² / (1 − e^(−t)),
// and ψ is increasing from ψ(0) = 0, so c_AB <= beta exactly when
// h_B <= h_A·e^(t*) with ψ(t*) = |AB| ln(beta) / h_A (see hshock_limit_size).
// For short edges ln c ≈ |h_B − h_A|/|AB|: beta-grading is the Lipschitz bound
// |∇h| <= ln(beta) in the limit.
//
// Why not the paper's single step h_big ← (beta/c)·h_big: it does not land on
// c = beta and, for a strong shock, overshoots badly (h_A = 1, h_B = 3,
// |AB| = 1, beta = 1.4 gives 0.687, below h_A, while the exact bound is
// 1.339), so it needs repeated sweeps to settle. limit_hshock instead sets the
// larger size to the exact bound, solved by safeguarded Newton, and processes
// vertices in Dijkstra order (smallest size first).
//
// A trap in the measure: the exact bound f(h_A) = h_A·e^(t*) is increasing in
// h_A only while the ratio it allows is <= e^(t_c) ≈ 4.92 (t_c solves
// t = 2(1 − e^(−t)); this holds while |AB| <= 3.19·h_A/ln(beta)). On longer
// edges a *smaller* h_A allows a *larger* h_B, because the edge grows long in
// h_A's metric (h_A = 0.01, |AB| = 1, beta = 1.4 would allow h_B = 3.3 while
// h_A = 0.1 allows only 0.52). hshock_limit_size therefore returns the
// monotone envelope: the exact bound in the normal regime, and below
// h_A = |AB| ln(beta)/(2 t_c) the constant 1.54·|AB| ln(beta) (compare the
// Lipschitz limit h_A + |AB| ln(beta)). With a bound that is increasing and
// never below h_A, Knuth's generalisation of Dijkstra to such "superior"
// functions applies: each vertex is final when popped, one correction per
// edge and direction suffices, O(E log V), and the result is the largest
// field below the input that meets the bound on every edge — the same fixed
// point that repeated sweeps with the same bound reach. Every edge then has
// c <= beta, with equality on the corrected edges in the normal regime.
//
// Rounding: ln c is computed to about (h/|AB|)·1e-16 absolute, so on edges
// many orders of magnitude shorter than the sizes c can exceed beta by that
// much; at ordinary ratios it is exact to ~1e-15.
#pragma once

#include <array>
#include <vector>

#include "absl/status/statusor.h"
#include "core/geom/vec.h"

namespace bicameral {

// Metric length of an edge of Euclidean length `length` whose end sizes are
// h_a and h_b, for a geometric size law along it. A series expansion is used
// when h_a ≈ h_b, so the value is accurate to rounding for any ratio.
// \pre h_a > 0, h_b > 0, length >= 0
double metric_length(double h_a, double h_b, double length);

// H-shock of the edge: max(h_b/h_a, h_a/h_b)^(1/metric_length), >= 1.
// A zero-length edge has shock 1 if h_a == h_b and +inf otherwise.
// \pre h_a > 0, h_b > 0, length >= 0
double hshock(double h_a, double h_b, double length);

// The largest size h_big >= h_small allowed at the other end of an edge of
// length `length`: the largest with hshock(h_small, h_big, length) <= beta
// (equality) while length·ln(beta)/h_small <= 2 t_c ≈ 3.19, and beyond that
// the monotone envelope 1.54·length·ln(beta) (see above). Non-decreasing in
// h_small, increasing in length; h_small at length 0.
// \pre h_small > 0, length >= 0, beta > 1
double hshock_limit_size(double h_small, double length, double beta);

// Limits the H-shock of a size field on a graph.
// @param[in] points  #V list of vertex positions (model units)
// @param[in] edges   #E list of vertex index pairs; self-loops are ignored,
//                    duplicates are harmless
// @param[in] sizes   #V list of sizes at the vertices (> 0)
// @param[in] beta    H-shock bound (> 1, e.g. 1.2–2.0)
// @return #V list of sizes, each <= its input, with hshock <= beta on every
//         edge (to rounding), and the largest such field; InvalidArgument for
//         a size count that differs from #V, a non-finite point, a size that
//         is not finite and > 0, an edge index out of range, or a beta that
//         is not finite and > 1; Internal if the work bound is broken.
absl::StatusOr<std::vector<double>> limit_hshock(const std::vector<Vec3>& points,
                                                 const std::vector<std::array<int, 2>>& edges,
                                                 std::vector<double> sizes, double beta);

/// \overload for a planar background mesh.
absl::StatusOr<std::vector<double>> limit_hshock(const std::vector<Vec2>& points,
                                                 const std::vector<std::array<int, 2>>& edges,
                                                 std::vector<double> sizes, double beta);

}  // namespace bicameral
