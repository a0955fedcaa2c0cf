// File: flip_valence.h
// Edge flips towards regular node valence on a planar triangle mesh. A
// frontal-Delaunay mesh of a graded field has nodes with 5 and 7 edges side
// by side; flipping the edge between them makes both 6, and the smoother
// then makes the triangles rounder. The pass comes after the Delaunay flips
// that follow smoothing (mesh_planar_domain.cpp), so nothing undoes it.
//
// The edge a-b shared by triangles (c, a, b) and (d, b, a) becomes c-d when
// that brings the four nodes' edge counts closer to ideal (6 inside; on the
// boundary, one more than the interior angle holds at 60°), both new
// triangles are counter-clockwise (exact orient2d), and the pair's smallest
// angle stays at least min(its smallest angle before, floor_deg). Each
// triangle flips at most once per call; an edge between two fixed nodes (a
// boundary segment has two) never flips.
#pragma once

#include <vector>

#include "core/mesh/tri_mesh2.h"
#include "core/mesh/cancel.h"

namespace bicameral {

// @param[in,out] mesh       triangles counter-clockwise
// @param[in]     fixed      #points: true for the domain's points
// @param[in]     floor_deg  the smallest angle a flip may leave (if it was larger)
// @param[in]     cancel     polled (may be null); once it fires no more edges
//                           flip: the caller checks it and stops
// @return #points: true for the nodes of every flipped pair
std::vector<bool> flip_towards_regular_valence(TriMesh2& mesh, const std::vector<bool>& fixed, double floor_deg,
                                               const CancelToken* cancel = nullptr);

}  // namespace bicameral
