// File: face_chambers.h
// The local chambers of one face, from its loop segments, in the face's
// chart: a face-interior source gives a chamber around its point; an
// edge-based loop segment (vertex or edge-interior source) gives a chamber
// whose fronts start from the segment's boundary nodes on both sides of the
// source node. Each face of a vertex shared by several faces gets its own
// chamber this way, from its own loop segment.
//
// Each side follows the boundary from the source only while it stays within
// 30° of its first node's direction seen from the source (the fronts are
// laid on rays from the source and would fold past a boundary corner); the
// zone's nodes beyond are left to the residual.
//
// A loop segment that does not contain its source node (a zone that reaches
// this face only across a neighbour's edge, or a segment on another loop)
// gets no chamber: its boundary nodes, already spaced by the edge law, are
// left to the residual mesher, which follows the same size law there.
#pragma once

#include <vector>

#include "core/boundary/loop_segments.h"
#include "core/chamber/local_chamber.h"
#include "core/flatten/face_chart.h"

namespace bicameral {

// @param[in] segments     find_loop_segments() of the face
// @param[in] loops        face_loop_nodes() of the face (loop order)
// @param[in] first_point  #loops: index in the face's domain points of each
//                         loop's first node (loop l node i is first_point[l] + i)
// @param[in] vg           the sources of the controls
// @param[in] controls     the request's local controls
// @param[in] chart        the face's chart (sizes are divided by its stretch)
// @param[in] points       the face's domain points in the chart
// @return the chambers, one per loop segment that has one (see above).
std::vector<LocalChamber> face_chambers(const std::vector<LoopSegment>& segments,
                                        const std::vector<std::vector<LoopNode>>& loops,
                                        const std::vector<int>& first_point, const VirtualGeometry& vg,
                                        const std::vector<LocalControl>& controls, const FaceChart& chart,
                                        const std::vector<Vec2>& points);

}  // namespace bicameral
