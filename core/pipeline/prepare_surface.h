// File: prepare_surface.h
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
#include "core/sizing/chamber_size_field.h"
#include "core/sizing/geometric_sizes.h"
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
  std::vector<int> face_ids;        // CAD ids of the faces to mesh (their groups are meshed whole)
  BoundaryDiscretization boundary;  // of every edge of the whole surface
};

struct PreparedSurface {
  // The validated input; where a closed face was cut (build_cut_topology),
  // the input with that face's triangles split along the cuts.
  Surface surface;
  SizingRequest sizing;
  MeshOptions options;
  Topology topology;
  VirtualGeometry virtual_geometry;
  BoundaryDiscretization boundary;
  // Indices into topology.groups of the groups this request meshes, in
  // increasing order: every group, those holding a face job's faces, or
  // none (options.discretize_only). One job each (mesh_group.h).
  std::vector<int> groups_to_mesh;
  // The CAD face ids this request outputs, increasing: one FaceMesh each.
  std::vector<int> face_ids_to_mesh;
  // (CAD face id, index into topology.groups) of every face id, by id.
  std::vector<std::pair<int, int>> group_of_face_id;
  // The size at any point of the surface, from the controls' laws.
  std::shared_ptr<const SourceSizeField> size_field;
  // The same laws continued from the layered chambers' own spacing
  // (chamber_size_field.h); null when no control has layers.
  std::shared_ptr<const ChamberSizeField> chamber_size_field;
  // The sizes the geometry asks for (curvature, proximity) at every input
  // node; null when it asks for nothing finer than s_g anywhere.
  std::shared_ptr<const GeometricSizes> geometric_sizes;
  // What faces are meshed and measured against: the layered chambers'
  // field where there is one, else the controls' laws.
  const SizeField3& target_size_field() const {
    return chamber_size_field ? static_cast<const SizeField3&>(*chamber_size_field) : *size_field;
  }
  // The finest size under s_g the controls other than `control` ask at p
  // in the target's terms (+inf where none does).
  double finest_refining_without(const Vec3& p, int control) const {
    return chamber_size_field ? chamber_size_field->finest_refining_without(p, control)
                              : size_field->finest_refining_without(p, control);
  }
  // What was changed in the request to mesh it (controls moved onto the
  // topology they were meant for), for the caller.
  std::vector<RequestWarning> warnings;
  // Element count expected from the size field, before meshing.
  std::uint64_t estimated_elements = 0;
};

// Area of a face's input triangles.
double face_area(const Surface& surface, const TopoFace& face);

// Elements of the ideal shape that tile the faces at the requested sizes:
// their area over the element area at s_g, finer where the geometric sizes
// ask for it, plus, around each source, the extra elements of its refined (or
// fewer of its coarsened) zone, ∫ 2πr (1/h(r)² − 1/s_g²) dr (every source's,
// even for a few faces: an upper bound).
// @param[in] geometric  may be null (no geometric sizing)
// @param[in] count_coarsening  false: a coarsened zone (a control larger
//            than s_g) takes nothing off, for an upper bound: the boundary,
//            the geometry and the gradation keep a mesh finer there than
//            the control alone asks
std::uint64_t estimate_elements(const Surface& s, const Topology& topology, const std::vector<int>& faces,
                                const SizingRequest& sizing, const VirtualGeometry& vg, const GeometricSizes* geometric,
                                bool count_coarsening = true);
// Index into topology.groups of the group that makes the output face `face_id`; -1 if none.
int group_of_face_id(const PreparedSurface& prepared, int face_id);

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
