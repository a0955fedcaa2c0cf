// File: measure_quality.h
// Quality and size conformity of one face mesh (DESIGN.md §7): the per-face
// numbers streamed with each FaceMesh; merge_quality.h sums them up.
#pragma once

#include <functional>

#include "core/geom/vec.h"
#include "core/mesh/cancel.h"
#include "core/mesh/face_mesh.h"
#include "core/mesh/parallel_runner.h"
#include "core/quality/quality_stats.h"

namespace bicameral {

// Measures every element and every unique edge of `mesh` in one pass each.
//
// @param[in] mesh       the face: nodes, elements (3 or 4 local node indices,
//                       counter-clockwise seen from outside), zones (#e, or
//                       shorter: missing entries are residual). node_ids, if
//                       it has one id per node, names the nodes in `seams`
//                       (otherwise local indices do); node ids are assumed
//                       unique within the face.
// @param[in] target     the size field in 3D: the wanted edge length at a
//                       point (length unit). Called once per unique edge, at
//                       its midpoint.
// @param[in] normal_at  the reference outward surface normal at a point (any
//                       length). Called once per element, at its centroid.
// @return the statistics; p1/p99 are exact order statistics of the
//         per-element values (selected within the one sketch bin that holds
//         the rank, see QuantileSketch::add_all_exact). Elements with an out-of-range node index count as
//         degenerate and are otherwise ignored. Never fails; once `cancel`
//         (may be null) fires, the statistics stop where they are (the caller
//         checks the token and discards them). `parallel` (may be empty)
//         runs the element metrics in blocks; the figures do not depend on
//         it. normal_at must then be safe to call from several threads.
QualityStats measure_quality(const FaceMesh& mesh, const std::function<double(const Vec3&)>& target,
                             const std::function<Vec3(const Vec3&)>& normal_at, const CancelToken* cancel = nullptr,
                             const ParallelRunner& parallel = {});

}  // namespace bicameral
