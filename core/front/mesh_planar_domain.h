// File: mesh_planar_domain.h
// The front mesher's public entry point: a planar domain and a size field in,
// a conforming triangle mesh out. Pipeline: validate the loops
// (validate_planar_domain.h), build their constrained Delaunay triangulation
// (constrained_delaunay.h), refine it frontally (frontal_insertion.h), split
// the few badly shaped leftovers (refine_shapes.h), then smooth the interior
// nodes (core/smooth) and restore the Delaunay diagonals.
#pragma once

#include <cstddef>

#include "absl/status/statusor.h"
#include "core/front/planar_domain.h"
#include "core/front/size_field.h"
#include "core/front/tri_mesh2.h"
#include "core/mesh/cancel.h"

namespace bicameral {

struct FrontOptions {
  std::size_t max_points = 20'000'000;  // hard bound: ResourceExhausted beyond it
  int smoothing_passes = 3;             // 0 = off
  // Smoothing also tries each star's optimal-Delaunay place (smooth_mesh.h).
  // Off for the triangles of a quad face: with it, the L-shaped plate's 90°
  // corners came out with two quads of 45° each (scaled Jacobian 0.707).
  bool optimal_delaunay_smoothing = true;
  // Right isosceles triangles along the loops' cross field (cross_field.h)
  // for faces recombined into quads; the shape clean-up, the equilateral
  // smoothing and the flips are skipped, as they would undo the right angles.
  bool right_angled = false;
};

// @param[in] domain   loops of boundary nodes (planar_domain.h); also any
//                     points no loop uses, which become fixed interior nodes
// @param[in] size     target edge length field, > 0 on the domain
// @param[in] options  bounds and smoothing
// @param[in] cancel   optional; polled in every phase, often enough that a
//                     cancel stops the run within a few milliseconds
// @return the mesh: points[0 .. domain.points.size()) are the domain's points
//   unchanged and in order, new interior points follow; triangles are
//   counter-clockwise (orient2d kPositive), tile the domain exactly, and every
//   loop segment is an edge of exactly one triangle (never split).
//   Errors: InvalidArgument (naming loop and segment) for a malformed
//   domain, or for a size field value that is not finite and positive;
//   ResourceExhausted past options.max_points; the cancel token's status
//   (Cancelled / DeadlineExceeded); Internal for a broken invariant.
absl::StatusOr<TriMesh2> mesh_planar_domain(const PlanarDomain& domain, const SizeField2& size,
                                            const FrontOptions& options, const CancelToken* cancel = nullptr);

}  // namespace bicameral
