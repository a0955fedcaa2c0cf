// File: mesher_service.cc
#include "server/mesher_service.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include <grpcpp/support/method_handler.h>
#include <spdlog/spdlog.h>
#include <tbb/info.h>

#include "absl/strings/str_format.h"
#include "api/chunk_face.h"
#include "api/convert.h"
#include "core/mesh/status_macros.h"
#include "core/mesh/tsan_handoff.h"
#include "core/pipeline/mesh_group.h"
#include "core/pipeline/mesh_surface.h"
#include "server/parse_request.h"

namespace bicameral {

// What the face jobs of one call share with its handler thread. The
// admission ticket lives here, so the call keeps its slot until the handler
// and every one of its jobs are done: a call that ended early (an error, its
// deadline, the client's cancel) is still counted while its running jobs
// wind down.
struct MesherService::CallState {
  std::shared_ptr<const PreparedSurface> prepared;
  CancelToken cancel;
  std::mutex mutex;
  std::condition_variable ready;
  std::deque<absl::StatusOr<FaceResult>> done;  // finished faces (or a job's error), not yet written
  int pending = 0;                                // jobs queued or running
  bool handler_done = false;
  AdmissionControl::Ticket ticket;

  CallState(CancelToken::Clock::time_point deadline, AdmissionControl::Ticket t)
      : cancel(deadline), ticket(std::move(t)) {}
  // With mutex held: the last of the handler and the jobs gives the slot back.
  void release_if_done() {
    if (handler_done && pending == 0) ticket = AdmissionControl::Ticket();
  }
};

namespace {

CancelToken::Clock::time_point deadline_of(const grpc::ServerContext& context) {
  const auto remaining = context.deadline() - std::chrono::system_clock::now();
  // gRPC reports "no deadline" as the far future; cap it so the clock cannot overflow.
  const auto cap = std::chrono::hours(24 * 365);
  return CancelToken::Clock::now() + std::min<std::chrono::system_clock::duration>(remaining, cap);
}

// One job: mesh a face group, never let an exception reach the pool thread.
absl::StatusOr<std::vector<FaceResult>> run_group(const PreparedSurface& prepared, const CancelToken& cancel,
                                                  int group) {
  try {
    return mesh_group(prepared, group, &cancel);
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
      admission_(limits.admission) {
  request_limits_.surface.max_triangles = limits.pipeline.max_input_triangles;
  request_limits_.max_boundary_nodes = 3 * limits.pipeline.max_output_elements;
  // Method 0 is MeshSurface, 1 GetStats (the order of mesher.proto).
  MarkMethodStreamed(0, new grpc::internal::SplitServerStreamingHandler<grpc::ByteBuffer, v1::MeshEvent>(
                            [this](grpc::ServerContext* context, MeshStream* stream) {
                              return mesh_surface(context, stream);
                            }));
  MarkMethodStreamed(1, new grpc::internal::StreamedUnaryHandler<grpc::ByteBuffer, v1::ServerStats>(
                            [this](grpc::ServerContext* context, StatsStream* stream) {
                              return get_stats(context, stream);
                            }));
}

MesherService::~MesherService() {
  std::unique_lock<std::mutex> lock(jobs_mutex_);
  jobs_done_.wait(lock, [&] { return jobs_ == 0; });
}

void MesherService::start_draining(std::chrono::system_clock::time_point cancel_at) {
  cancel_at_ = cancel_at.time_since_epoch().count();
  stats_.draining = true;
}

bool MesherService::wait_idle(std::chrono::milliseconds bound) {
  std::unique_lock<std::mutex> lock(jobs_mutex_);
  return jobs_done_.wait_for(lock, bound, [&] { return jobs_ == 0; });
}

absl::Status MesherService::cancellation(const grpc::ServerContext& context) const {
  const auto now = std::chrono::system_clock::now();
  // The server's deadline runs from when the headers arrived, the client's
  // from when it sent them: the client gives up (and cancels) first, by the
  // transit and scheduling delay. A cancel that close to the deadline is the
  // deadline's.
  constexpr auto kDeadlineSkew = std::chrono::milliseconds(200);
  if (context.deadline() <= now + kDeadlineSkew) return absl::DeadlineExceededError("the call's deadline passed");
  if (stats_.draining && now.time_since_epoch().count() >= cancel_at_)
    return absl::CancelledError("the call was cancelled by the server's shutdown (its --grace_seconds ran out)");
  return absl::CancelledError("the call was cancelled by the client");
}

grpc::Status MesherService::get_stats(grpc::ServerContext* context, StatsStream* stream) {
  if (auto st = auth_.check(*context); !st.ok()) return to_grpc_status(st);
  grpc::ByteBuffer bytes;
  if (!stream->Read(&bytes))
    return to_grpc_status(context->IsCancelled() ? cancellation(*context)
                                                 : absl::InvalidArgumentError("the call carried no request message"));
  v1::StatsRequest request;
  if (auto st = parse_request(&bytes, &request); !st.ok()) return to_grpc_status(st);
  v1::ServerStats response;
  stats_.to_proto(admission_.calls(), &response);
  stream->Write(response);
  return grpc::Status::OK;
}

grpc::Status MesherService::mesh_surface(grpc::ServerContext* context, MeshStream* stream) {
  const auto start = std::chrono::steady_clock::now();
  ++stats_.calls_started;
  std::string job_id;
  const absl::Status status = mesh(context, stream, &job_id, start);
  if (status.ok()) {
    ++stats_.calls_succeeded;
    stats_.record_latency(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  } else {
    ++stats_.calls_failed;
    if (absl::IsCancelled(status) || absl::IsDeadlineExceeded(status)) ++stats_.calls_cancelled;
    if (job_id.empty()) job_id = next_job_id();
    spdlog::warn("[{}] {} {}", job_id, absl::StatusCodeToString(status.code()), std::string(status.message()));
  }
  return to_grpc_status(status);
}

absl::StatusOr<std::shared_ptr<const PreparedSurface>> MesherService::prepare_watched(grpc::ServerContext& context,
                                                                                      CoreRequest& core,
                                                                                      CancelToken& cancel) {
  // prepare_surface runs on the handler's thread, which cannot also watch
  // the call: a watcher passes the client's cancel (and the shutdown's, which
  // cancels the call when the grace runs out) to the token its stages poll.
  std::mutex mutex;
  std::condition_variable done_cv;
  bool done = false;
  std::thread watcher([&] {
    std::unique_lock<std::mutex> lock(mutex);
    while (!done_cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; }))
      if (context.IsCancelled()) {
        cancel.cancel();
        return;
      }
  });
  auto prepared = prepare_surface(std::move(core.surface), std::move(core.sizing), core.options, limits_.pipeline,
                                  &cancel, core.face_job ? &*core.face_job : nullptr);
  {
    std::lock_guard<std::mutex> lock(mutex);
    done = true;
  }
  done_cv.notify_one();
  watcher.join();
  if (!prepared.ok() && context.IsCancelled()) return cancellation(context);
  return prepared;
}

absl::Status MesherService::mesh(grpc::ServerContext* context, MeshStream* stream, std::string* job_id,
                                 std::chrono::steady_clock::time_point start) {
  // Nothing of the message is read until the caller is known and admitted.
  BICAMERAL_RETURN_IF_ERROR(auth_.check(*context));
  if (stats_.draining) return absl::UnavailableError("the server is shutting down");
  auto ticket = admission_.admit(0, 0);
  if (!ticket.ok()) {
    ++stats_.calls_rejected;
    return ticket.status();
  }
  v1::MeshRequest request;
  {
    grpc::ByteBuffer bytes;
    if (!stream->Read(&bytes))
      return context->IsCancelled() ? cancellation(*context)
                                    : absl::InvalidArgumentError("the call carried no request message");
    if (auto st = ticket->add_bytes(bytes.Length()); !st.ok()) {
      ++stats_.calls_rejected;
      return st;
    }
    BICAMERAL_RETURN_IF_ERROR(parse_request(&bytes, &request));
  }
  *job_id = request.request_id().empty() ? next_job_id() : request.request_id();
  BICAMERAL_ASSIGN_OR_RETURN(CoreRequest core, request_from_proto(request, request_limits_));
  request.Clear();

  auto state = std::make_shared<CallState>(deadline_of(*context), std::move(*ticket));
  const bool face_job = core.face_job.has_value();
  BICAMERAL_ASSIGN_OR_RETURN(state->prepared, prepare_watched(*context, core, state->cancel));
  const auto& topo = state->prepared->topology;
  const int faces = static_cast<int>(state->prepared->face_ids_to_mesh.size());
  if (auto st = state->ticket.add_faces(faces); !st.ok()) {
    ++stats_.calls_rejected;
    return st;
  }
  spdlog::info("[{}] accepted: {} triangles, {} of {} faces{}, {} edges, about {} elements", *job_id,
               state->prepared->surface.triangles.size(), faces, state->prepared->group_of_face_id.size(),
               face_job ? " (face job)" : "", topo.edges.size(), state->prepared->estimated_elements);

  v1::MeshEvent event;
  auto* accepted = event.mutable_accepted();
  accepted_to_proto(*state->prepared, *job_id, accepted);
  accepted->mutable_limits()->set_max_input_triangles(limits_.pipeline.max_input_triangles);
  accepted->mutable_limits()->set_max_output_elements(limits_.pipeline.max_output_elements);
  accepted->mutable_limits()->set_max_message_bytes(limits_.max_message_bytes);
  if (!stream->Write(event)) return absl::CancelledError("the client went away");
  for (const RequestWarning& w : state->prepared->warnings) {
    v1::MeshEvent warning;
    warning_to_proto(w, warning.mutable_warning());
    spdlog::info("[{}] warning: {}: {}", *job_id, w.field, w.message);
    if (!stream->Write(warning)) return absl::CancelledError("the client went away");
  }

  enqueue_faces(state);
  absl::Status status = stream_faces(context, stream, *state, *job_id, start);
  // Queued jobs of a call that failed end at their first token check,
  // running ones at the mesher's next poll; the last one out frees the slot.
  if (!status.ok()) state->cancel.cancel();
  std::lock_guard<std::mutex> lock(state->mutex);
  state->handler_done = true;
  state->release_if_done();
  return status;
}

void MesherService::enqueue_faces(const std::shared_ptr<CallState>& state) {
  const std::vector<int>& to_mesh = state->prepared->groups_to_mesh;
  state->pending = static_cast<int>(to_mesh.size());
  stats_.queued_faces += state->pending;
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    jobs_ += state->pending;
  }
  tsan_release(state.get());  // the call's state, as the jobs will read it (tsan_handoff.h)
  for (int g : to_mesh) {
    pool_.enqueue([state, g, this] {
      tsan_acquire(state.get());
      --stats_.queued_faces;
      ++stats_.running_faces;
      absl::StatusOr<std::vector<FaceResult>> result = run_group(*state->prepared, state->cancel, g);
      --stats_.running_faces;
      {
        std::lock_guard<std::mutex> lock(state->mutex);
        if (result.ok()) {
          for (FaceResult& face : *result) state->done.push_back(std::move(face));
        } else {
          state->done.push_back(result.status());
        }
        --state->pending;
        state->release_if_done();
        state->ready.notify_one();
      }
      // The job's last touch of the service: the destructor waits for it.
      std::lock_guard<std::mutex> lock(jobs_mutex_);
      --jobs_;
      jobs_done_.notify_all();
    });
  }
}

absl::Status MesherService::stream_faces(grpc::ServerContext* context, MeshStream* stream, CallState& state,
                                         const std::string& job_id, std::chrono::steady_clock::time_point start) {
  const int faces = static_cast<int>(state.prepared->face_ids_to_mesh.size());
  SummaryBuilder summary(state.prepared->boundary.node_count);
  v1::MeshEvent event;
  // Progress within faces, between the faces' own events: when the work
  // has moved, at most every kProgressEvery.
  constexpr auto kProgressEvery = std::chrono::milliseconds(250);
  auto last_progress = std::chrono::steady_clock::now();
  std::uint64_t last_points = 0;
  for (int written = 0; written < faces;) {
    std::unique_lock<std::mutex> lock(state.mutex);
    state.ready.wait_for(lock, std::chrono::milliseconds(10), [&] { return !state.done.empty(); });
    if (context->IsCancelled()) return cancellation(*context);
    if (state.done.empty()) {
      lock.unlock();
      const auto now = std::chrono::steady_clock::now();
      const std::uint64_t points = state.cancel.progress();
      if (now - last_progress >= kProgressEvery && points != last_points) {
        event.Clear();
        progress_to_proto(*state.prepared, points, written, faces, event.mutable_progress());
        stream->Write(event);
        last_progress = now;
        last_points = points;
      }
      continue;
    }
    absl::StatusOr<FaceResult> result = std::move(state.done.front());
    state.done.pop_front();
    lock.unlock();
    if (!result.ok()) return result.status();
    summary.add(*result);
    spdlog::debug("[{}] face {}: {} elements, min angle {:.2f}, {:.3f} s", job_id, result->mesh.face_id,
                  result->mesh.element_count(), result->quality.triangle.min_angle_deg.min, result->seconds);
    ++stats_.faces_meshed;
    stats_.elements_meshed += result->mesh.element_count();
    const FaceChunks chunks(*result, state.prepared->options.statistics_only, limits_.chunk_bytes);
    for (int k = 0; k < chunks.size(); ++k) {
      event.Clear();
      chunks.fill(k, event.mutable_face());
      if (!stream->Write(event)) return absl::CancelledError("the client went away");
    }
    ++written;
    event.Clear();
    progress_to_proto(*state.prepared, state.cancel.progress(), written, faces, event.mutable_progress());
    stream->Write(event);
  }
  const SurfaceSummary total =
      summary.finish(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  event.Clear();
  summary_to_proto(total, job_id, event.mutable_summary());
  stream->Write(event);
  spdlog::info("[{}] done: {} faces, {} elements, min angle {:.2f}, {:.3f} s", job_id, total.faces, total.elements,
               total.quality.triangle.min_angle_deg.min, total.wall_seconds);
  return absl::OkStatus();
}

}  // namespace bicameral
