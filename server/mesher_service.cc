// File: mesher_service.cc
#include "server/mesher_service.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>

#include <spdlog/spdlog.h>
#include <tbb/info.h>

#include "absl/strings/str_format.h"
#include "api/chunk_face.h"
#include "api/convert.h"
#include "core/mesh/tsan_handoff.h"
#include "core/pipeline/mesh_face.h"
#include "core/pipeline/mesh_surface.h"

namespace bicameral {
namespace {

// What the face jobs of one call hand back to its handler thread. Shared
// with the jobs, so that a job finishing after the call ended is harmless.
struct CallState {
  std::shared_ptr<const PreparedSurface> prepared;
  CancelToken cancel;
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<absl::StatusOr<FaceResult>> done;  // finished faces (or a job's error), not yet written
  int pending = 0;                                // jobs queued or running

  explicit CallState(CancelToken::Clock::time_point deadline) : cancel(deadline) {}
};

CancelToken::Clock::time_point deadline_of(const grpc::ServerContext& context) {
  const auto remaining = context.deadline() - std::chrono::system_clock::now();
  // gRPC reports "no deadline" as the far future; cap it so the clock cannot overflow.
  const auto cap = std::chrono::hours(24 * 365);
  return CancelToken::Clock::now() + std::min<std::chrono::system_clock::duration>(remaining, cap);
}

// One job: mesh a face group, never let an exception reach the pool thread.
absl::StatusOr<std::vector<FaceResult>> run_group(const CallState& state, int group) {
  try {
    return mesh_group(*state.prepared, group, &state.cancel);
  } catch (const std::bad_alloc&) {
    return absl::ResourceExhaustedError(absl::StrFormat("face group %d: out of memory", group));
  } catch (const std::exception& e) {  // a library threw: fail this call, keep serving
    return absl::InternalError(absl::StrFormat("face group %d: %s", group, e.what()));
  }
}

}  // namespace

MesherService::MesherService(int threads, ServiceLimits limits, TokenAuth auth)
    : workers_(threads > 0 ? threads : tbb::info::default_concurrency()),
      parallelism_(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(workers_) + 1),
      pool_(workers_, /*reserved_for_masters=*/0),
      limits_(limits),
      auth_(std::move(auth)),
      admission_(limits.admission) {}

grpc::Status MesherService::GetStats(grpc::ServerContext* context, const v1::StatsRequest*,
                                     v1::ServerStats* response) {
  if (auto st = auth_.check(*context); !st.ok()) return to_grpc_status(st);
  stats_.to_proto(admission_.calls(), response);
  return grpc::Status::OK;
}

grpc::Status MesherService::MeshSurface(grpc::ServerContext* context, const v1::MeshRequest* request,
                                        grpc::ServerWriter<v1::MeshEvent>* writer) {
  const auto start = std::chrono::steady_clock::now();
  ++stats_.calls_started;
  const std::string job_id = request->request_id().empty()
                                 ? absl::StrFormat("job-%d", next_job_.fetch_add(1))
                                 : request->request_id();
  grpc::Status status = mesh(context, *request, writer, job_id, start);
  if (status.ok()) {
    ++stats_.calls_succeeded;
    stats_.record_latency(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } else {
    ++stats_.calls_failed;
    const auto code = status.error_code();
    if (code == grpc::StatusCode::CANCELLED || code == grpc::StatusCode::DEADLINE_EXCEEDED) ++stats_.calls_cancelled;
    spdlog::warn("[{}] {} {}", job_id, absl::StatusCodeToString(static_cast<absl::StatusCode>(code)),
                 status.error_message());
  }
  return status;
}

grpc::Status MesherService::mesh(grpc::ServerContext* context, const v1::MeshRequest& request,
                                 grpc::ServerWriter<v1::MeshEvent>* writer, const std::string& job_id,
                                 std::chrono::steady_clock::time_point start) {
  if (auto st = auth_.check(*context); !st.ok()) return to_grpc_status(st);
  if (stats_.draining) return grpc::Status(grpc::StatusCode::UNAVAILABLE, "the server is shutting down");
  auto ticket = admission_.admit(0, request.ByteSizeLong());
  if (!ticket.ok()) {
    ++stats_.calls_rejected;
    return to_grpc_status(ticket.status());
  }

  auto core = request_from_proto(request);
  if (!core.ok()) return to_grpc_status(core.status());

  auto state = std::make_shared<CallState>(deadline_of(*context));
  const bool face_job = core->face_job.has_value();
  auto prepared = prepare_surface(std::move(core->surface), std::move(core->sizing), core->options, limits_.pipeline,
                                  &state->cancel, face_job ? &*core->face_job : nullptr);
  if (!prepared.ok()) return to_grpc_status(prepared.status());
  state->prepared = *prepared;
  const auto& topo = state->prepared->topology;
  const std::vector<int>& to_mesh = state->prepared->groups_to_mesh;
  const int faces = static_cast<int>(state->prepared->face_ids_to_mesh.size());
  if (auto st = ticket->add_faces(faces); !st.ok()) {
    ++stats_.calls_rejected;
    return to_grpc_status(st);
  }
  spdlog::info("[{}] accepted: {} triangles, {} of {} faces{}, {} edges, about {} elements", job_id,
               state->prepared->surface.triangles.size(), faces, state->prepared->group_of_face_id.size(),
               face_job ? " (face job)" : "", topo.edges.size(), state->prepared->estimated_elements);

  v1::MeshEvent event;
  auto* accepted = event.mutable_accepted();
  accepted_to_proto(*state->prepared, job_id, accepted);
  accepted->mutable_limits()->set_max_input_triangles(limits_.pipeline.max_input_triangles);
  accepted->mutable_limits()->set_max_output_elements(limits_.pipeline.max_output_elements);
  accepted->mutable_limits()->set_max_message_bytes(limits_.max_message_bytes);
  if (!writer->Write(event)) return grpc::Status(grpc::StatusCode::CANCELLED, "the client went away");

  state->pending = static_cast<int>(to_mesh.size());
  stats_.queued_faces += static_cast<int>(to_mesh.size());
  tsan_release(state.get());  // the call's state, as the jobs will read it (tsan_handoff.h)
  for (int g : to_mesh) {
    pool_.enqueue([state, g, stats = &stats_] {
      tsan_acquire(state.get());
      --stats->queued_faces;
      ++stats->running_faces;
      absl::StatusOr<std::vector<FaceResult>> result = run_group(*state, g);
      --stats->running_faces;
      std::lock_guard<std::mutex> lock(state->mutex);
      if (result.ok()) {
        for (FaceResult& face : *result) state->done.push_back(std::move(face));
      } else {
        state->done.push_back(result.status());
      }
      --state->pending;
      state->ready.notify_one();
    });
  }

  SummaryBuilder summary(state->prepared->boundary.node_count);
  absl::Status error;
  for (int written = 0; written < faces && error.ok();) {
    std::unique_lock<std::mutex> lock(state->mutex);
    state->ready.wait_for(lock, std::chrono::milliseconds(10), [&] { return !state->done.empty(); });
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
    spdlog::debug("[{}] face {}: {} elements, min angle {:.2f}, {:.3f} s", job_id, result->mesh.face_id,
                  result->mesh.element_count(), result->quality.triangle.min_angle_deg.min, result->seconds);
    ++stats_.faces_meshed;
    stats_.elements_meshed += result->mesh.element_count();
    v1::FaceMesh face;
    face_to_proto(*result, state->prepared->options.statistics_only, &face);
    for (v1::FaceMesh& chunk : chunk_face(std::move(face), limits_.chunk_bytes)) {
      event.Clear();
      *event.mutable_face() = std::move(chunk);
      if (!writer->Write(event)) {
        error = absl::CancelledError("the client went away");
        break;
      }
    }
    ++written;
    event.Clear();
    event.mutable_progress()->set_faces_done(written);
    event.mutable_progress()->set_faces_total(faces);
    writer->Write(event);
  }
  if (!error.ok()) {
    // Stop the call's remaining faces: queued jobs end at their first token
    // check, running ones at the mesher's next poll.
    state->cancel.cancel();
    // Hold the admission ticket until the jobs have really stopped, so the
    // in-flight counts stay true; bounded, the jobs poll the token.
    std::unique_lock<std::mutex> lock(state->mutex);
    state->ready.wait_for(lock, std::chrono::seconds(10), [&] {
      state->done.clear();
      return state->pending == 0;
    });
    return to_grpc_status(error);
  }
  const SurfaceSummary total =
      summary.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  event.Clear();
  summary_to_proto(total, job_id, event.mutable_summary());
  writer->Write(event);
  spdlog::info("[{}] done: {} faces, {} elements, min angle {:.2f}, {:.3f} s", job_id, total.faces, total.elements,
               total.quality.triangle.min_angle_deg.min, total.wall_seconds);
  return grpc::Status::OK;
}

}  // namespace bicameral
