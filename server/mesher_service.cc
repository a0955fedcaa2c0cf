// File: mesher_service.cc
#include "server/mesher_service.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>

#include <spdlog/spdlog.h>

#include "absl/strings/str_format.h"
#include "core/pipeline/mesh_face.h"
#include "core/pipeline/mesh_surface.h"
#include "server/convert.h"

namespace bicameral {
namespace {

// What the face jobs of one call hand back to its handler thread. Shared
// with the jobs, so that a job finishing after the call ended is harmless.
struct CallState {
  std::shared_ptr<const PreparedSurface> prepared;
  CancelToken cancel;
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<absl::StatusOr<FaceResult>> done;  // finished, not yet written
  int running = 0;                                // jobs started or queued

  explicit CallState(CancelToken::Clock::time_point deadline) : cancel(deadline) {}
};

CancelToken::Clock::time_point deadline_of(const grpc::ServerContext& context) {
  const auto remaining = context.deadline() - std::chrono::system_clock::now();
  // gRPC reports "no deadline" as the far future; cap it so the clock cannot overflow.
  const auto cap = std::chrono::hours(24 * 365);
  return CancelToken::Clock::now() + std::min<std::chrono::system_clock::duration>(remaining, cap);
}

}  // namespace

MesherService::MesherService(int threads, ServiceLimits limits)
    : pool_(threads > 0 ? threads : tbb::task_arena::automatic), limits_(limits) {}

grpc::Status MesherService::MeshSurface(grpc::ServerContext* context, const v1::MeshRequest* request,
                                        grpc::ServerWriter<v1::MeshEvent>* writer) {
  const auto start = std::chrono::steady_clock::now();
  ++active_calls_;
  struct Leave {
    std::atomic<int>& n;
    ~Leave() { --n; }
  } leave{active_calls_};
  const std::string job_id = request->request_id().empty()
                                 ? absl::StrFormat("job-%d", next_job_.fetch_add(1))
                                 : request->request_id();
  auto fail = [&](const absl::Status& st) {
    spdlog::warn("[{}] rejected: {} {}", job_id, absl::StatusCodeToString(st.code()), std::string(st.message()));
    return to_grpc_status(st);
  };

  auto surface = surface_from_proto(request->surface());
  if (!surface.ok()) return fail(surface.status());
  auto sizing = sizing_from_proto(request->sizing());
  if (!sizing.ok()) return fail(sizing.status());
  auto options = options_from_proto(*request);
  if (!options.ok()) return fail(options.status());

  auto state = std::make_shared<CallState>(deadline_of(*context));
  auto prepared = prepare_surface(std::move(*surface), std::move(*sizing), *options, limits_.pipeline, &state->cancel);
  if (!prepared.ok()) return fail(prepared.status());
  state->prepared = *prepared;
  const auto& topo = state->prepared->topology;
  const int faces = static_cast<int>(topo.faces.size());
  spdlog::info("[{}] accepted: {} triangles, {} faces, {} edges, about {} elements", job_id,
               state->prepared->surface.triangles.size(), faces, topo.edges.size(),
               state->prepared->estimated_elements);

  v1::MeshEvent event;
  auto* accepted = event.mutable_accepted();
  accepted_to_proto(*state->prepared, job_id, accepted);
  accepted->mutable_limits()->set_max_input_triangles(limits_.pipeline.max_input_triangles);
  accepted->mutable_limits()->set_max_output_elements(limits_.pipeline.max_output_elements);
  accepted->mutable_limits()->set_max_message_bytes(limits_.max_message_bytes);
  if (!writer->Write(event)) return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");

  state->running = faces;
  for (int f = 0; f < faces; ++f) {
    pool_.enqueue([state, f] {
      // mesh_face polls the token itself: a cancelled call's queued faces end at once.
      absl::StatusOr<FaceResult> result = absl::InternalError("face job did not run");
      try {
        result = mesh_face(*state->prepared, f, &state->cancel);
      } catch (const std::bad_alloc&) {
        result = absl::ResourceExhaustedError(absl::StrFormat("face index %d: out of memory", f));
      } catch (const std::exception& e) {  // a library threw: fail this call, keep serving
        result = absl::InternalError(absl::StrFormat("face index %d: %s", f, e.what()));
      }
      std::lock_guard<std::mutex> lock(state->mutex);
      state->done.push_back(std::move(result));
      --state->running;
      state->ready.notify_one();
    });
  }

  SummaryBuilder summary(state->prepared->boundary.node_count);
  absl::Status error;
  for (int written = 0; written < faces && error.ok();) {
    std::unique_lock<std::mutex> lock(state->mutex);
    state->ready.wait_for(lock, std::chrono::milliseconds(20), [&] { return !state->done.empty(); });
    if (context->IsCancelled()) {
      error = absl::CancelledError("the call was cancelled by the client");
      break;
    }
    if (state->done.empty()) continue;
    absl::StatusOr<FaceResult> result = std::move(state->done.front());
    state->done.pop_front();
    lock.unlock();
    if (!result.ok()) {
      error = result.status();
      break;
    }
    summary.add(*result);
    event.Clear();
    face_to_proto(*result, state->prepared->options.statistics_only, event.mutable_face());
    if (!writer->Write(event)) {
      error = absl::CancelledError("the client went away");
      break;
    }
    ++written;
    event.Clear();
    event.mutable_progress()->set_faces_done(written);
    event.mutable_progress()->set_faces_total(faces);
    writer->Write(event);
  }
  if (!error.ok()) {
    // Stop the call's remaining faces; jobs already running poll the token.
    state->cancel.cancel();
    return fail(error);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const SurfaceSummary total = summary.finish(wall);
  event.Clear();
  summary_to_proto(total, job_id, event.mutable_summary());
  writer->Write(event);
  spdlog::info("[{}] done: {} faces, {} elements, min angle {:.2f}, {:.3f} s", job_id, total.faces, total.elements,
               total.quality.triangle.min_angle_deg.min, wall);
  return grpc::Status::OK;
}

}  // namespace bicameral
