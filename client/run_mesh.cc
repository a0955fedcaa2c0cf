// File: run_mesh.cc
#include "client/run_mesh.h"

#include <chrono>
#include <mutex>

#include <grpcpp/grpcpp.h>

#include "absl/strings/str_format.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/pipeline/mesh_surface.h"
#include "server/convert.h"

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

absl::StatusOr<MeshOutcome> mesh_remote(const std::string& server, const v1::MeshRequest& request,
                                        double deadline_seconds, const ProgressFn& progress) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(kMaxReceiveBytes);
  args.SetMaxSendMessageSize(kMaxReceiveBytes);
  auto channel = grpc::CreateCustomChannel(server, grpc::InsecureChannelCredentials(), args);
  auto stub = v1::Mesher::NewStub(channel);
  grpc::ClientContext context;
  if (deadline_seconds > 0)
    context.set_deadline(std::chrono::system_clock::now() +
                         std::chrono::microseconds(static_cast<std::int64_t>(deadline_seconds * 1e6)));
  auto reader = stub->MeshSurface(&context, request);
  MeshOutcome out;
  v1::MeshEvent event;
  bool has_summary = false;
  while (reader->Read(&event)) {
    switch (event.event_case()) {
      case v1::MeshEvent::kAccepted: out.accepted = event.accepted(); break;
      case v1::MeshEvent::kFace: {
        auto face = face_from_proto(event.face());
        if (!face.ok()) {
          context.TryCancel();
          return face.status();
        }
        out.faces.push_back(std::move(*face));
        out.face_stats.push_back(stats_only(event.face()));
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
      return absl::UnavailableError(absl::StrFormat("server %s: %s", server, status.error_message()));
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
