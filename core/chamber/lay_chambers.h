// File: lay_chambers.h
// Chamber I of one face: each chamber's template laid (in a chart of its
// own where it has one, chamber_chart.h), the layers advanced together
// (grow_chambers.h), relaxed (relax_chambers.h), and the part of the face
// they leave handed to the residual as planar domains (residual_domains.h).
#pragma once

#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "core/chamber/grow_chambers.h"
#include "core/chamber/local_chamber.h"
#include "core/chamber/residual_domains.h"
#include "core/flatten/face_chart.h"
#include "core/mesh/cancel.h"
#include "core/mesh/zoned_mesh2.h"

namespace bicameral {

// Pair groups: 0 is the residual's, each chamber layer has its own above it
// (1 + chamber index * kLayersPerChamberGroup + layer).
inline constexpr int kLayersPerChamberGroup = 4096;

struct LaidChambers {
  // The face's points first (the loops' nodes, in order), then the chamber
  // nodes; the chamber triangles (zone kChamber), a pair group per chamber
  // layer, polar-ring cells to settle, and the sources of face-interior
  // controls (those whose chamber kept nothing are embedded points of the
  // residual domain holding them).
  ZonedMesh2 mesh;
  std::vector<ResidualDomain> residual;  // its point_index refers to mesh.mesh.points
};

// @param[in] face        the face's loops in its chart (no embedded points)
// @param[in] chambers    face_chambers() of the face
// @param[in] chart       the face's chart
// @param[in] own_charts  chamber_charts() of the face (#chambers, nulls allowed)
// @param[in] grow        the advance's options (the other controls' finer laws)
// @return the laid chambers; InvalidArgument/Unimplemented naming the control
//         (sizing.local_controls[i]) whose template cannot be built; the
//         errors of grow_chambers and residual_domains; the cancel token's status.
absl::StatusOr<LaidChambers> lay_chambers(const PlanarDomain& face, const std::vector<LocalChamber>& chambers,
                                          const FaceChart& chart,
                                          const std::vector<std::unique_ptr<FaceChart>>& own_charts,
                                          const CancelToken* cancel = nullptr, const GrowOptions& grow = {});

}  // namespace bicameral
