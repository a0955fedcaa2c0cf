// File: chamber_template.h
// The ideal layered mesh of one local chamber, before it meets anything:
// the paper's templates, picked by the kind of source and the angle at it.
//
//   face-interior source   six equilateral triangles around the source, then
//                          hexagonal rings of equilateral triangles (a
//                          triangle lattice along `direction`), one ring per
//                          front advance, laid out past R so the zone's
//                          circle (or square) is covered once truncated;
//                          with a layer function or a linear g(r), circular
//                          fronts at the layer radii instead, zipped by
//                          quality (rows);
//   corner / edge point    the fronts advance from the boundary nodes of the
//                          loop segment: the interior angle α at the source
//                          is split into m sectors; m is chosen so that the
//                          sector lattice's triangles (β = α/m at the source,
//                          (180° − β)/2 at the other corners) are as close to
//                          equilateral as possible: a fan of m triangles at
//                          the source, split into finer rows at every front.
//                          Where no m gives a lattice with angles >= 48°
//                          (α near 90°, or below ~45°) the rows pattern
//                          takes over, its fronts pinned to the boundary
//                          nodes and closed across the sectors;
//   tri = right            square grids in sectors of about 90° (right
//   (and every quad face)  isosceles triangles); near 60° or 120°, where no
//                          sector count gives square enough rhombi, the
//                          quadrant's grid mapped in polar coordinates onto
//                          the corner, whose sides the boundary stage spaced
//                          for it (core/boundary/quad_corner.h).
// The boundary nodes at the source are never moved and none is added: the
// fronts meet each side exactly at its k-th node (spacing from the edge size
// law), and pattern nodes past the zone's last side node are forbidden.
#pragma once

#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/local_chamber.h"

namespace bicameral {

// @param[in] chamber        the chamber (edge-based: side_a, side_b and
//                           source_point index domain_points; each side has
//                           at least one node)
// @param[in] domain_points  the face's points in the chart
// @return the template; InvalidArgument for a chamber without sides or
//         with a degenerate opening; ResourceExhausted past
//         kMaxTemplateTriangles or kMaxChamberLayers.
// True for a graded chamber of right-triangle cells (every graded chamber
// of a quad face): laid as polar rings (polar_patterns.cpp), a sector of
// them about a boundary source.
bool laid_as_polar_rings(const LocalChamber& chamber);

absl::StatusOr<ChamberTemplate> build_chamber_template(const LocalChamber& chamber,
                                                       const std::vector<Vec2>& domain_points);

}  // namespace bicameral
