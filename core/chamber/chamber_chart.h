// File: chamber_chart.h
// A local chamber of a curved face, laid in a chart of its own
// (core/flatten/local_chart.h) and mapped into the face's chart.
//
// The face's chart may change scale fast across a chamber (a full
// cylinder's annulus by e^(z/r)); laid there at the scale of its source, a
// chamber would be a geodesic disc to first order only. In the chamber's own
// chart, the patch of the surface around the source flattened on its own,
// the template is the planar one (R and the sizes divided by that chart's
// stretch at the source), its zone is decided there, and each template node
// then goes to the face chart through the surface: node → 3D → face chart.
// Boundary nodes of an edge-based chamber stay the face's points, and a
// face-interior chamber's centre stays its source.
#pragma once

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/local_chamber.h"
#include "core/flatten/face_chart.h"
#include "core/mesh/cancel.h"

namespace bicameral {

// The chart each chamber is laid in: a chart of its own (chart_around, the
// input triangles within R + 3 s_l) where the face chart's scale varies by
// more than 2% over the chamber's disc, null elsewhere (always on a planar
// face, whose chart is exact; below 2% an own chart would only add its
// rounding, which can flip the choice between near-equal corner patterns).
// A patch that cannot be flattened (its boundary pinches, rare) is retried
// 1.2x and 1.5x larger, then the chamber is laid in the face chart at its
// source's scale, as a geodesic disc to first order.
// @param[in] surface, face  the curved face's input triangles
// @param[in] chart          the face's chart
// @param[in] chambers       face_chambers() of the face
// @param[in] points         the face's domain points in the chart
// @param[in] cancel         optional, polled once per chamber
// @return #chambers charts or nulls; the cancel token's status when stopped.
absl::StatusOr<std::vector<std::unique_ptr<FaceChart>>> chamber_charts(const Surface& surface, const TopoFace& face,
                                                                       const FaceChart& chart,
                                                                       const std::vector<LocalChamber>& chambers,
                                                                       const std::vector<Vec2>& points,
                                                                       const CancelToken* cancel = nullptr);

// @param[in] chamber        the chamber in the face chart (face_chambers.h)
// @param[in] domain_points  the face's points in the face chart
// @param[in] face_chart     the face's chart
// @param[in] own_chart      a chart of the surface around the source that
//                           holds the chamber's geodesic disc (chart_around)
// @return the template's triangles in the zone (decided in the own chart),
//         those outside over their nodes only (notch fillers), and those
//         nodes, over face-chart positions, ChamberTemplate::in_zone set; the
//         errors of build_chamber_template.
absl::StatusOr<ChamberTemplate> build_chamber_template_in_own_chart(const LocalChamber& chamber,
                                                                    const std::vector<Vec2>& domain_points,
                                                                    const FaceChart& face_chart,
                                                                    const FaceChart& own_chart);

}  // namespace bicameral
