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

#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/local_chamber.h"
#include "core/flatten/face_chart.h"

namespace bicameral {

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
