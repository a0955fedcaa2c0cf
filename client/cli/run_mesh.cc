// File: run_mesh.cc
#include "client/cli/run_mesh.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <numeric>
#include <optional>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "absl/container/flat_hash_map.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_split.h"
#include "api/chunk_face.h"
#include "api/convert.h"
#include "api/pem.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/mesh/status_macros.h"
#include "core/pipeline/mesh_surface.h"

namespace bicameral {
namespace {

// The client trusts its own server's answers up to protobuf's hard limit.
constexpr int kMaxReceiveBytes = 2047 << 20;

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

namespace {

std::shared_ptr<grpc::Channel> make_channel(const ServerAddress& server, bool round_robin,
                                            const std::shared_ptr<grpc::ChannelCredentials>& credentials) {
  grpc::ChannelArguments args;
  args.SetMaxReceiveMessageSize(kMaxReceiveBytes);
  args.SetMaxSendMessageSize(kMaxReceiveBytes);
  // Spreads the calls over every address the target resolves to (a list, or
  // the DNS name of a headless Service); pick_first would use one of them.
  if (round_robin) args.SetLoadBalancingPolicyName("round_robin");
  return grpc::CreateCustomChannel(server.target, credentials, args);
}

void prepare_context(const ServerAddress& server, grpc::ClientContext* context) {
  if (!server.token.empty()) context->AddMetadata("authorization", "Bearer " + server.token);
  if (server.deadline_seconds > 0)
    context->set_deadline(std::chrono::system_clock::now() +
                          std::chrono::microseconds(static_cast<std::int64_t>(server.deadline_seconds * 1e6)));
}

// Reads one MeshSurface stream to its end: faces (reassembled from their
// chunks) go to on_face, with their statistics-only copy.
using FaceFn = std::function<absl::Status(FaceMesh&&, v1::FaceMesh&&)>;
absl::Status read_stream(const ServerAddress& server, v1::Mesher::Stub& stub, grpc::ClientContext& context,
                         const v1::MeshRequest& request, const FaceFn& on_face, const ProgressFn& progress,
                         v1::Accepted* accepted, v1::Summary* summary, std::vector<v1::Warning>* warnings = nullptr) {
  auto reader = stub.MeshSurface(&context, request);
  v1::MeshEvent event;
  FaceAssembler assembler;
  bool has_summary = false;
  while (reader->Read(&event)) {
    switch (event.event_case()) {
      case v1::MeshEvent::kAccepted:
        if (accepted) *accepted = event.accepted();
        break;
      case v1::MeshEvent::kFace: {
        absl::StatusOr<bool> complete = assembler.add(event.face());
        absl::Status st = complete.status();
        if (st.ok() && *complete) st = on_face(std::move(assembler.mesh()), std::move(assembler.stats()));
        if (!st.ok()) {
          context.TryCancel();
          reader->Finish();
          return st;
        }
        break;
      }
      case v1::MeshEvent::kProgress:
        if (progress)
          progress({static_cast<int>(event.progress().faces_done()), static_cast<int>(event.progress().faces_total()),
                    event.progress().fraction()});
        break;
      case v1::MeshEvent::kSummary:
        if (summary) *summary = event.summary();
        has_summary = true;
        break;
      case v1::MeshEvent::kWarning:
        if (warnings) warnings->push_back(event.warning());
        break;
      case v1::MeshEvent::EVENT_NOT_SET: break;
    }
  }
  const grpc::Status status = reader->Finish();
  if (!status.ok()) {
    if (status.error_code() == grpc::StatusCode::UNAVAILABLE)
      return absl::UnavailableError(absl::StrFormat("server %s: %s", server.target, status.error_message()));
    return from_grpc_status(status);
  }
  if (!has_summary) return absl::DataLossError(absl::StrFormat("server %s: the stream ended without a summary", server.target));
  return absl::OkStatus();
}

// The whole-surface stages of a request in this process, through the same
// conversions and checks as the server (a face job included); with_edges
// keeps every edge's discretization for the Accepted event whatever the
// request says.
absl::StatusOr<std::shared_ptr<const PreparedSurface>> prepare_in_process(const v1::MeshRequest& request,
                                                                          bool with_edges) {
  BICAMERAL_ASSIGN_OR_RETURN(CoreRequest core, request_from_proto(request));
  if (with_edges) core.options.include_edge_discretization = true;
  return prepare_surface(std::move(core.surface), std::move(core.sizing), core.options, PipelineLimits{}, nullptr,
                         core.face_job ? &*core.face_job : nullptr);
}

// Faces in increasing face id, whatever order they finished in: the files
// of one request are the same from run to run and between the modes.
void sort_by_face(MeshOutcome& out) {
  std::vector<std::size_t> order(out.face_stats.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return out.face_stats[a].face_id() < out.face_stats[b].face_id(); });
  std::vector<v1::FaceMesh> stats;
  for (std::size_t i : order) stats.push_back(std::move(out.face_stats[i]));
  out.face_stats = std::move(stats);
  std::sort(out.faces.begin(), out.faces.end(), [](const FaceMesh& a, const FaceMesh& b) { return a.face_id < b.face_id; });
}

}  // namespace

absl::StatusOr<MeshOutcome> mesh_remote(const ServerAddress& server, const v1::MeshRequest& request,
                                        const ProgressFn& progress) {
  auto credentials = channel_credentials(server);
  if (!credentials.ok()) return credentials.status();
  auto stub = v1::Mesher::NewStub(make_channel(server, /*round_robin=*/false, *credentials));
  grpc::ClientContext context;
  prepare_context(server, &context);
  MeshOutcome out;
  const bool keep_arrays = !request.options().statistics_only();
  auto on_face = [&](FaceMesh&& face, v1::FaceMesh&& stats) {
    if (keep_arrays) out.faces.push_back(std::move(face));
    out.face_stats.push_back(std::move(stats));
    return absl::OkStatus();
  };
  if (auto st = read_stream(server, *stub, context, request, on_face, progress, &out.accepted, &out.summary,
                            &out.warnings);
      !st.ok())
    return st;
  sort_by_face(out);
  return out;
}

std::vector<std::string> split_server_list(const std::string& servers) {
  // A gRPC target with a scheme (ipv4:a,b  dns:name  unix:path) is one
  // channel, even with commas: its resolver gives the addresses.
  if (servers.find("://") != std::string::npos || servers.rfind("ipv4:", 0) == 0 || servers.rfind("ipv6:", 0) == 0 ||
      servers.rfind("dns:", 0) == 0 || servers.rfind("unix:", 0) == 0)
    return {servers};
  std::vector<std::string> out;
  for (absl::string_view part : absl::StrSplit(servers, ',', absl::SkipWhitespace()))
    out.emplace_back(absl::StripAsciiWhitespace(part));
  return out;
}

namespace {

// Face ids in `count` shares (fewer with fewer groups) of about equal area,
// largest first: the largest face groups start first and the small ones fill
// in. A group (the faces meshed as one, mesh_group.h) stays in one share.
std::vector<std::vector<int>> area_shares(const PreparedSurface& p, std::size_t count, std::vector<double>* share_area) {
  const std::vector<int>& groups = p.groups_to_mesh;
  std::vector<double> area(p.topology.groups.size(), 0.0);
  for (int g : groups)
    for (int f : p.topology.groups[g].faces) area[g] += face_area(p.surface, p.topology.faces[f]);
  std::vector<int> by_area = groups;
  std::stable_sort(by_area.begin(), by_area.end(), [&](int a, int b) { return area[a] > area[b]; });
  const std::size_t share_count = std::min<std::size_t>(groups.size(), count);
  std::vector<std::vector<int>> shares(share_count);
  share_area->assign(share_count, 0.0);
  for (int g : by_area) {
    const std::size_t k = static_cast<std::size_t>(
        std::min_element(share_area->begin(), share_area->end()) - share_area->begin());
    for (int id : p.topology.groups[g].face_ids)
      if (std::binary_search(p.face_ids_to_mesh.begin(), p.face_ids_to_mesh.end(), id)) shares[k].push_back(id);
    (*share_area)[k] += area[g];
  }
  return shares;
}

// The faces a fan-out got back, measured here exactly as one server measures
// its faces, so that the summary (merged percentiles, conformity across
// shared edges) is the single-server one; out's faces, face_stats and
// summary (without its wall time and job id).
absl::Status measure_received(const PreparedSurface& p, std::vector<FaceMesh> received,
                              const absl::flat_hash_map<int, double>& mesh_seconds, int threads, MeshOutcome* out) {
  std::sort(received.begin(), received.end(), [](const FaceMesh& a, const FaceMesh& b) { return a.face_id < b.face_id; });
  std::vector<absl::StatusOr<FaceResult>> measured(received.size(), absl::UnknownError("not measured"));
  parallel_for_each(static_cast<int>(received.size()), threads, [&](int i) {
    const int id = received[i].face_id;
    measured[i] = !std::binary_search(p.face_ids_to_mesh.begin(), p.face_ids_to_mesh.end(), id)
                      ? absl::DataLossError(absl::StrFormat("a server returned face %d, not asked for", id))
                      : measure_face(p, std::move(received[i]));
  });
  SummaryBuilder summary(p.boundary.node_count);
  for (auto& m : measured) {
    if (!m.ok()) return m.status();
    const auto seconds = mesh_seconds.find(m->mesh.face_id);
    m->seconds = seconds == mesh_seconds.end() ? 0.0 : seconds->second;
    summary.add(*m);
    v1::FaceMesh stats;
    face_to_proto(*m, /*statistics_only=*/true, &stats);
    out->face_stats.push_back(std::move(stats));
    if (!p.options.statistics_only) out->faces.push_back(std::move(m->mesh));
  }
  summary_to_proto(summary.finish(0), "", &out->summary);
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<MeshOutcome> mesh_fan_out(const std::vector<ServerAddress>& servers, int calls,
                                         const v1::MeshRequest& request, int threads, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  if (servers.empty()) return absl::InvalidArgumentError("--server: no address");
  calls = std::max<int>(calls, 1);
  // The whole-surface stages run here, with the same core the servers run:
  // their boundary goes with every face job, and the faces that come back
  // are measured against the same size field.
  if (request.has_face_job()) return absl::InvalidArgumentError("face_job: a fan-out makes its own face jobs");
  const bool user_wants_edges = request.options().include_edge_discretization();
  auto prepared = prepare_in_process(request, /*with_edges=*/true);
  if (!prepared.ok()) return prepared.status();
  const PreparedSurface& p = **prepared;
  const std::string job_id = request.request_id().empty() ? "fan-out" : request.request_id();
  v1::Accepted accepted;
  accepted_to_proto(p, job_id, &accepted);

  const std::vector<int>& faces = p.face_ids_to_mesh;
  std::vector<double> share_area;
  const std::vector<std::vector<int>> shares = area_shares(p, 4 * static_cast<std::size_t>(calls), &share_area);

  std::vector<std::shared_ptr<grpc::Channel>> channels;
  for (const ServerAddress& server : servers) {
    auto credentials = channel_credentials(server);
    if (!credentials.ok()) return credentials.status();
    channels.push_back(make_channel(server, /*round_robin=*/true, *credentials));
  }

  std::mutex mutex;  // guards everything below it
  std::size_t next_share = 0;
  absl::Status first_error;
  std::vector<grpc::ClientContext*> in_flight;
  std::vector<FaceMesh> received;
  absl::flat_hash_map<int, double> mesh_seconds;  // by face id, as the servers timed them
  int done = 0;
  // The whole call's share done: finished shares by area, plus each call in
  // flight's own fraction of its share.
  double total_area = 0, finished_area = 0;
  for (double a : share_area) total_area += a;
  std::vector<double> flight_area(static_cast<std::size_t>(calls), 0.0), flight_fraction(flight_area.size(), 0.0);
  auto report = [&] {  // with mutex held
    if (!progress) return;
    double area = finished_area;
    for (std::size_t w = 0; w < flight_area.size(); ++w) area += flight_area[w] * flight_fraction[w];
    const int total = static_cast<int>(faces.size());
    progress({done, total, done == total ? 1.0 : std::min(0.99, total_area > 0 ? area / total_area : 0.0)});
  };
  auto worker = [&](int w) {
    const ServerAddress& server = servers[static_cast<std::size_t>(w) % servers.size()];
    auto stub = v1::Mesher::NewStub(channels[static_cast<std::size_t>(w) % channels.size()]);
    v1::MeshRequest call_request = request;  // one copy of the surface per worker
    call_request.mutable_options()->set_include_edge_discretization(false);
    // The faces are measured here, so they must come with their arrays even
    // when the caller asked for statistics only.
    call_request.mutable_options()->set_statistics_only(false);
    call_request.set_request_id(absl::StrFormat("%s/%d", job_id, w));
    for (;;) {
      grpc::ClientContext context;
      prepare_context(server, &context);
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (!first_error.ok() || next_share == shares.size()) return;
        flight_area[w] = share_area[next_share];
        flight_fraction[w] = 0;
        face_job_to_proto(accepted, shares[next_share++], call_request.mutable_face_job());
        in_flight.push_back(&context);  // so that a failing call elsewhere can cancel it
      }
      auto on_face = [&](FaceMesh&& face, v1::FaceMesh&& stats) {
        std::lock_guard<std::mutex> lock(mutex);
        mesh_seconds[stats.face_id()] = stats.mesh_seconds();
        received.push_back(std::move(face));
        ++done;
        report();
        return absl::OkStatus();
      };
      auto on_progress = [&](const MeshProgress& share) {
        std::lock_guard<std::mutex> lock(mutex);
        flight_fraction[w] = share.fraction;
        report();
      };
      absl::Status st = read_stream(server, *stub, context, call_request, on_face, on_progress, nullptr, nullptr);
      std::lock_guard<std::mutex> lock(mutex);
      finished_area += flight_area[w];
      flight_area[w] = 0;
      in_flight.erase(std::find(in_flight.begin(), in_flight.end(), &context));
      if (!st.ok() && first_error.ok()) {
        first_error = st;
        for (grpc::ClientContext* other : in_flight) other->TryCancel();  // the call has failed: stop the rest
      }
    }
  };
  std::vector<std::thread> workers;
  for (int w = 0; w < calls; ++w) workers.emplace_back(worker, w);
  for (std::thread& t : workers) t.join();
  if (!first_error.ok()) return first_error;
  if (received.size() != faces.size())
    return absl::DataLossError(absl::StrFormat("the servers returned %d faces of %d", received.size(), faces.size()));

  MeshOutcome out;
  out.accepted = accepted;
  if (!user_wants_edges) out.accepted.clear_edges();
  for (const RequestWarning& w : p.warnings) warning_to_proto(w, &out.warnings.emplace_back());
  if (auto st = measure_received(p, std::move(received), mesh_seconds, threads, &out); !st.ok()) return st;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.summary.set_wall_seconds(wall);
  out.summary.set_job_id(job_id);
  return out;
}

absl::StatusOr<MeshOutcome> mesh_embedded(const v1::MeshRequest& request, int threads, const ProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  auto prepared = prepare_in_process(request, /*with_edges=*/false);
  if (!prepared.ok()) return prepared.status();
  const PreparedSurface& p = **prepared;

  MeshOutcome out;
  const std::string job_id = request.request_id().empty() ? "embedded" : request.request_id();
  accepted_to_proto(p, job_id, &out.accepted);
  for (const RequestWarning& w : p.warnings) warning_to_proto(w, &out.warnings.emplace_back());
  SummaryBuilder summary(p.boundary.node_count);
  const int total = static_cast<int>(p.face_ids_to_mesh.size());
  CancelToken token;  // never cancelled: it counts the work for the progress
  std::mutex mutex;   // guards out, summary and the progress calls
  auto report = [&] {  // with mutex held
    v1::Progress event;
    progress_to_proto(p, token.progress(), static_cast<int>(out.face_stats.size()), total, &event);
    progress({static_cast<int>(event.faces_done()), total, event.fraction()});
  };
  absl::Status st;
  std::condition_variable finished;
  bool done = false;
  std::thread mesher([&] {
    absl::Status result = mesh_all_faces(p, threads, &token, [&](FaceResult&& face) {
      std::lock_guard<std::mutex> lock(mutex);
      summary.add(face);
      v1::FaceMesh stats;
      face_to_proto(face, /*statistics_only=*/true, &stats);
      out.face_stats.push_back(std::move(stats));
      if (!p.options.statistics_only) out.faces.push_back(std::move(face.mesh));
      if (progress) report();
    });
    std::lock_guard<std::mutex> lock(mutex);
    st = std::move(result);
    done = true;
    finished.notify_one();
  });
  {
    // Between faces, the work within them, a few times a second.
    std::unique_lock<std::mutex> lock(mutex);
    std::uint64_t shown = 0;
    while (!finished.wait_for(lock, std::chrono::milliseconds(200), [&] { return done; })) {
      if (progress && token.progress() != shown) {
        shown = token.progress();
        report();
      }
    }
  }
  mesher.join();
  if (!st.ok()) return st;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary_to_proto(summary.finish(wall), job_id, &out.summary);
  sort_by_face(out);
  return out;
}

}  // namespace bicameral
