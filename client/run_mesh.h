// File: run_mesh.h
// The two ways the CLI meshes: through a server (the gRPC stream) or
// embedded (the same core in-process). Both return the same outcome, so the
// writers and the report do not know which one ran.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "bicameral/v1/mesher.pb.h"
#include "core/mesh/face_mesh.h"

namespace bicameral {

struct MeshOutcome {
  v1::Accepted accepted;
  std::vector<FaceMesh> faces;          // in the order they finished
  std::vector<v1::FaceMesh> face_stats; // same order: quality and timing, no arrays
  v1::Summary summary;
};

using ProgressFn = std::function<void(int done, int total)>;

// @param[in] deadline_seconds  0 = none
absl::StatusOr<MeshOutcome> mesh_remote(const std::string& server, const v1::MeshRequest& request,
                                        double deadline_seconds, const ProgressFn& progress);

// @param[in] threads  0 = one per core
absl::StatusOr<MeshOutcome> mesh_embedded(const v1::MeshRequest& request, int threads, const ProgressFn& progress);

}  // namespace bicameral
