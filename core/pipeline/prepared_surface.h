// File: prepared_surface.h
// Everything the per-face jobs share, computed once per request: the
// validated surface, its topology and the discretization of every edge.
// Immutable once built, so face jobs read it from any thread.
#pragma once

#include <memory>

#include "absl/status/statusor.h"
#include "core/boundary/boundary_discretization.h"
#include "core/boundary/virtual_geometry.h"
#include "core/mesh/cancel.h"
#include "core/mesh/sizing_request.h"
#include "core/mesh/surface.h"
#include "core/sizing/source_size_field.h"
#include "core/topology/topology.h"

namespace bicameral {

struct PipelineLimits {
  std::size_t max_input_triangles = 5'000'000;
  std::uint64_t max_output_elements = 50'000'000;
};

// Scale-out: one share of a surface spread over several replicas. Faces
// meshed from the same given boundary conform wherever they were meshed.
struct FaceJob {
  std::vector<int> face_ids;        // CAD ids of the faces to mesh
  BoundaryDiscretization boundary;  // of every edge of the whole surface
};

struct PreparedSurface {
  Surface surface;
  SizingRequest sizing;
  MeshOptions options;
  Topology topology;
  VirtualGeometry virtual_geometry;
  BoundaryDiscretization boundary;
  // Indices into topology.faces of the faces this request meshes, in
  // increasing order: every face, those of a face job, or none
  // (options.discretize_only).
  std::vector<int> faces_to_mesh;
  // The size at any point of the surface, from the controls' laws.
  std::shared_ptr<const SourceSizeField> size_field;
  // Element count expected from the size field, before meshing.
  std::uint64_t estimated_elements = 0;
};

// Area of a face's input triangles.
double face_area(const Surface& surface, const TopoFace& face);

// Elements of the ideal shape that tile `area` at the requested sizes: area
// over the element area at s_g, plus, around each source, the extra elements
// of its refined (or fewer of its coarsened) zone, ∫ 2πr (1/h(r)² − 1/s_g²) dr
// (every source's, even for a few faces: an upper bound).
std::uint64_t estimate_elements(double area, const SizingRequest& sizing, const VirtualGeometry& vg);

// Validates the request and runs the whole-surface stages (topology,
// virtual geometry: sources, soft points, edge size laws; edge
// discretization, or with a face job the check of its given boundary).
// @param[in] job  nullptr: mesh every face on a boundary discretized here
// @return InvalidArgument naming the field for bad input (face_job.* for a
//         face id the surface does not have or a boundary it could not
//         have), Unimplemented for an option this version does not build,
//         ResourceExhausted when the estimated element count of the faces
//         to mesh exceeds the budget.
absl::StatusOr<std::shared_ptr<const PreparedSurface>> prepare_surface(Surface surface, SizingRequest sizing,
                                                                      MeshOptions options,
                                                                      const PipelineLimits& limits,
                                                                      const CancelToken* cancel = nullptr,
                                                                      const FaceJob* job = nullptr);

}  // namespace bicameral
