// File: convert.h
// Proto ⇄ core translation, the only place where both worlds meet. The
// server and the CLI (in both its modes) convert through here, so a request
// is checked the same way wherever it runs.
#pragma once

#include <optional>

#include <grpcpp/support/status.h>

#include "absl/status/statusor.h"
#include "api/request_limits.h"
#include "bicameral/v1/mesher.pb.h"
#include "core/mesh/sizing_request.h"
#include "core/mesh/surface.h"
#include "core/pipeline/mesh_face.h"
#include "core/pipeline/mesh_surface.h"

namespace bicameral {

// Array shapes (coordinates in triples, one face id per triangle, ...) are
// checked here; values are checked by core/validate.
absl::StatusOr<Surface> surface_from_proto(const v1::Surface& in);
void surface_to_proto(const Surface& in, v1::Surface* out);

// Enums and defaults (beta 0 → 1.4, feature angle 0 → 30°); unknown or
// unspecified enum values are InvalidArgument naming the field.
absl::StatusOr<SizingRequest> sizing_from_proto(const v1::SizingRequest& in);
absl::StatusOr<MeshOptions> options_from_proto(const v1::MeshRequest& in);

void quality_to_proto(const QualityStats& in, v1::Quality* out);
void fidelity_to_proto(const ChartFidelity& in, v1::Fidelity* out);
// statistics_only drops the node and element arrays.
void face_to_proto(const FaceResult& in, bool statistics_only, v1::FaceMesh* out);
// Counts, and every edge's discretization when the request asked for it.
void accepted_to_proto(const PreparedSurface& prepared, const std::string& job_id, v1::Accepted* out);
// A face job's shapes (3 coordinates per node, edges in edge_id order, ids
// in range); prepare_surface checks the boundary against the surface.
absl::StatusOr<FaceJob> face_job_from_proto(const v1::FaceJob& in);
// The face job of `face_ids` on the boundary of an Accepted event that
// carries its edges (include_edge_discretization).
void face_job_to_proto(const v1::Accepted& accepted, const std::vector<int>& face_ids, v1::FaceJob* out);
void summary_to_proto(const SurfaceSummary& in, const std::string& job_id, v1::Summary* out);
void warning_to_proto(const RequestWarning& in, v1::Warning* out);

// The Progress event of a call: faces done of total, and the share of the
// meshing done, from the points the token counted (core/mesh/cancel.h)
// against the prepared surface's element estimate (Progress.fraction).
void progress_to_proto(const PreparedSurface& prepared, std::uint64_t points, int faces_done, int faces_total,
                       v1::Progress* out);

// A whole request in core terms: what prepare_surface takes.
struct CoreRequest {
  Surface surface;
  SizingRequest sizing;
  MeshOptions options;
  std::optional<FaceJob> face_job;
};
// The one translation of a MeshRequest, for the server and for the CLI's
// in-process runs alike: the counts of its repeated fields against `limits`
// first, then surface, sizing, options and face job, each checked for shape
// (values are checked by prepare_surface).
absl::StatusOr<CoreRequest> request_from_proto(const v1::MeshRequest& in, const RequestLimits& limits = {});

// absl::Status and grpc::Status share their canonical codes.
grpc::Status to_grpc_status(const absl::Status& status);
absl::Status from_grpc_status(const grpc::Status& status);

}  // namespace bicameral
