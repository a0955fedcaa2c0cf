// File: run_mesh.cc
#include "client/run_mesh.h"

#include <chrono>
#include <mutex>

#include <grpcpp/grpcpp.h>

#include "absl/strings/str_format.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/pipeline/mesh_surface.h"
#include "server/chunk_face.h"
#include "server/convert.h"
#include "server/tls.h"

namespace bicameral {
namespace {

// The client trusts its own server's answers up to protobuf's hard limit.
constexpr int kMaxReceiveBytes = 2047 << 20;

// Keeps a face's statistics without its arrays.
v1::FaceMesh stats_only(const v1::FaceMesh& face) {
  v1::FaceMesh out;
  out.set_face_id(face.face_id());
  out.set_element_type(face.element_type());
  out.set_mesh_seconds(face.mesh_seconds());
  *out.mutable_quality() = face.quality();
  return out;
}

}  // namespace

absl::StatusOr<std::shared_ptr<grpc::ChannelCredentials>> channel_credentials(const ServerAddress& server) {
  if (server.tls_ca.empty()) {
    if (!server.tls_cert.empty() || !server.tls_key.empty())
      return absl::InvalidArgumentError("--tls-cert/--tls-key need --tls-ca");
    return grpc::InsecureChannelCredentials();
  }
  grpc::SslCredentialsOptions options;
  auto ca = read_pem("--tls-ca", server.tls_ca);
  if (!ca.ok()) return ca.status();
  options.pem_root_certs = *ca;
  if (!server.tls_cert.empty() || !server.tls_key.empty()) {
    auto cert = read_pem("--tls-cert", server.tls_cert);
    if (!cert.ok()) return cert.status();
    auto key = read_pem("--tls-key", server.tls_key);
    if (!key.ok()) return key.status();
    options.pem_cert_chain = *cert;
    options.pem_private_key = *key;
  }
  return grpc::SslCredentials(options);
}

absl::StatusOr<MeshOutcome> mesh_remote(const ServerAddress& server, const v1::MeshRequest& request,
                                        const ProgressFn& progress) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(kMaxReceiveBytes);
  args.SetMaxSendMessageSize(kMaxReceiveBytes);
  auto credentials = channel_credentials(server);
  if (!credentials.ok()) return credentials.status();
  auto channel = grpc::CreateCustomChannel(server.target, *credentials, args);
  auto stub = v1::Mesher::NewStub(channel);
  grpc::ClientContext context;
  if (!server.token.empty()) context.AddMetadata("authorization", "Bearer " + server.token);
  if (server.deadline_seconds > 0)
    context.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::microseconds(static_cast<std::int64_t>(server.deadline_seconds * 1e6)));
  auto reader = stub->MeshSurface(&context, request);
  MeshOutcome out;
  v1::MeshEvent event;
  v1::FaceMesh partial;  // the face being assembled from its chunks
  bool has_summary = false;
  while (reader->Read(&event)) {
    switch (event.event_case()) {
      case v1::MeshEvent::kAccepted: out.accepted = event.accepted(); break;
      case v1::MeshEvent::kFace: {
        // Chunks of one face arrive in order; assemble before converting.
        if (event.face().chunks() > 1) {
          append_chunk(event.face(), &partial);
          if (event.face().chunk() + 1 < event.face().chunks()) break;
        } else {
          partial = event.face();
        }
        auto face = face_from_proto(partial);
        if (!face.ok()) {
          context.TryCancel();
          return face.status();
        }
        out.faces.push_back(std::move(*face));
        out.face_stats.push_back(stats_only(partial));
        break;
      }
      case v1::MeshEvent::kProgress:
        if (progress) progress(static_cast<int>(event.progress().faces_done()), static_cast<int>(event.progress().faces_total()));
        break;
      case v1::MeshEvent::kSummary:
        out.summary = event.summary();
        has_summary = true;
        break;
      case v1::MeshEvent::EVENT_NOT_SET: break;
    }
  }
  const grpc::Status status = reader->Finish();
  if (!status.ok()) {
    absl::Status st = from_grpc_status(status);
    if (status.error_code() == grpc::StatusCode::UNAVAILABLE)
      return absl::UnavailableError(absl::StrFormat("server %s: %s", server.target, status.error_message()));
    return st;
  }
  if (!has_summary) return absl::DataLossError("the stream ended without a summary");
  return out;
}

absl::StatusOr<MeshOutcome> mesh_embedded(const v1::MeshRequest& request, int threads, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto surface = surface_from_proto(request.surface());
  if (!surface.ok()) return surface.status();
  auto sizing = sizing_from_proto(request.sizing());
  if (!sizing.ok()) return sizing.status();
  auto options = options_from_proto(request);
  if (!options.ok()) return options.status();
  auto prepared = prepare_surface(std::move(*surface), std::move(*sizing), *options, PipelineLimits{});
  if (!prepared.ok()) return prepared.status();
  const PreparedSurface& p = **prepared;

  MeshOutcome out;
  const std::string job_id = request.request_id().empty() ? "embedded" : request.request_id();
  accepted_to_proto(p, job_id, &out.accepted);
  SummaryBuilder summary(p.boundary.node_count);
  const int total = static_cast<int>(p.topology.faces.size());
  absl::Status st = mesh_all_faces(p, threads, nullptr, [&](FaceResult&& face) {
    summary.add(face);
    v1::FaceMesh stats;
    face_to_proto(face, /*statistics_only=*/true, &stats);
    out.face_stats.push_back(std::move(stats));
    if (!p.options.statistics_only) out.faces.push_back(std::move(face.mesh));
    if (progress) progress(static_cast<int>(out.face_stats.size()), total);
  });
  if (!st.ok()) return st;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary_to_proto(summary.finish(wall), job_id, &out.summary);
  return out;
}

}  // namespace bicameral
