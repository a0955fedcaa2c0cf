// File: mesh_face.h
// One per-face job (DESIGN.md §2): the face's node loops in its own 2D
// frame, the front mesher on them, mapping back to 3D, quality statistics.
// Jobs of different faces are independent and may run concurrently.
#pragma once

#include <memory>

#include "absl/status/statusor.h"
#include "core/flatten/face_chart.h"
#include "core/flatten/measure_fidelity.h"
#include "core/mesh/face_mesh.h"
#include "core/pipeline/prepare_surface.h"
#include "core/quality/quality_stats.h"

namespace bicameral {

struct FaceResult {
  FaceMesh mesh;
  QualityStats quality;
  // Geometric fidelity and chart distortion (curved faces only: a planar
  // face's chart is its own plane, exact by construction).
  bool curved = false;
  ChartFidelity fidelity;
  double seconds = 0;  // wall time of this face's job
  // Split from one mesh with other faces (a face merged with a narrow
  // neighbour): interior nodes along the split are in both.
  bool shares_interior_nodes = false;
};

// Global ids of a face's interior nodes: (face index + 1) << kFaceIdShift
// plus a local counter, unique over the surface without coordination
// between jobs. Boundary nodes have ids below BoundaryDiscretization::node_count.
inline constexpr int kFaceIdShift = 36;

// One face of the topology (a whole CAD face, or one piece of a cut,
// creased or merged one: mesh_group.h makes the output faces of those).
// @param[in] face_index  index into prepared.topology.faces
// @return the face mesh; FailedPrecondition naming the face for a closed,
//         handled, multi-piece or pinched face (or any other unmeshable face),
//         Internal if every flattening folds,
//         Cancelled/DeadlineExceeded from the token.
absl::StatusOr<FaceResult> mesh_face(const PreparedSurface& prepared, int face_index,
                                     const CancelToken* cancel = nullptr);

// mesh_face without the measuring: the mesh and the chart it was made in.
struct MeshedFace {
  FaceMesh mesh;
  std::unique_ptr<FaceChart> chart;
};
absl::StatusOr<MeshedFace> mesh_face_only(const PreparedSurface& prepared, int face_index,
                                          const CancelToken* cancel = nullptr);

// The statistics of topology face `face_index`'s mesh, as mesh_face gives
// them. Polls `cancel` (may be null): once it fired, the figures are partial.
void measure_into(const PreparedSurface& prepared, int face_index, const FaceChart& chart, FaceResult& result,
                  const CancelToken* cancel = nullptr);

}  // namespace bicameral
