// File: local_chart.h
// A chart of the part of a curved face around one point: the face's input
// triangles within a ball about it, flattened on their own (flatten_face.h,
// free boundary first). A local chamber of geodesic radius R is laid there
// (core/chamber/chamber_chart.h): the face's chart keeps the whole face in
// one piece and so may change scale fast (a full cylinder's annulus grows
// by e^(z/r)), while a small patch of a developable surface unrolls without
// distortion, and a doubly curved patch of radius R on a surface of radius
// ρ has a scale that varies by about (R/ρ)²/4 across it.
#pragma once

#include <memory>

#include "absl/status/statusor.h"
#include "core/flatten/face_chart.h"

namespace bicameral {

// @param[in] surface  the validated surface
// @param[in] face     a curved face of it
// @param[in] centre   a point on the face
// @param[in] radius   > 0: the patch holds every triangle of the face
//                     within this 3D distance of centre that is connected to
//                     the one nearest to it through such triangles (so a
//                     geodesic disc of this radius lies inside it)
// @return the patch's chart (its to_3d, to_2d, stretch_at are the patch's;
//         points outside the patch map onto its boundary); FailedPrecondition
//         when the patch is not a disc with holes (its boundary pinches) or
//         the face has no triangle; Internal when no flattening of it is
//         one-to-one.
absl::StatusOr<std::unique_ptr<FaceChart>> chart_around(const Surface& surface, const TopoFace& face,
                                                        const Vec3& centre, double radius);

}  // namespace bicameral
