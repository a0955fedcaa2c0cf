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

// How to reach a server: TLS when tls_ca is given (mutual TLS with a client
// certificate and key), a bearer token when token is non-empty.
struct ServerAddress {
  std::string target;  // HOST:PORT
  std::string tls_ca, tls_cert, tls_key;  // PEM file paths
  std::string token;
  double deadline_seconds = 0;  // 0 = none
};

absl::StatusOr<MeshOutcome> mesh_remote(const ServerAddress& server, const v1::MeshRequest& request,
                                        const ProgressFn& progress);

// @param[in] threads  0 = one per core
absl::StatusOr<MeshOutcome> mesh_embedded(const v1::MeshRequest& request, int threads, const ProgressFn& progress);

}  // namespace bicameral
