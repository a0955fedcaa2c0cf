// File: mesher_service.h
// The bicameral.v1.Mesher service: checks the caller, admits the call, reads
// and translates the request, prepares the surface, schedules one job per
// face on the shared worker pool and streams each face as it finishes. No
// meshing logic lives here.
//
// Both methods are registered as streams whose request message the handler
// reads itself, as raw bytes (gRPC's split server streaming and streamed
// unary; clients see the usual typed API). So the token and the admission
// limits are checked on the initial metadata before a byte of the message
// is read: a refused call costs the server its HTTP/2 window, not its
// message. And bytes that do not parse are the caller's INVALID_ARGUMENT
// with the place they stop parsing, not the library's empty INTERNAL.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>

#include <grpcpp/support/byte_buffer.h>
#include <grpcpp/support/sync_stream.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include "api/convert.h"
#include "api/request_limits.h"
#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/pipeline/prepare_surface.h"
#include "server/admission.h"
#include "server/auth.h"
#include "server/server_stats.h"

namespace bicameral {

struct ServiceLimits {
  PipelineLimits pipeline;
  AdmissionLimits admission;
  std::uint64_t max_message_bytes = 64ull << 20;
  std::size_t chunk_bytes = 1u << 20;  // largest FaceMesh event
};

class MesherService final : public v1::Mesher::Service {
 public:
  // @param[in] threads  workers of the face pool shared by all calls (0 = all cores)
  MesherService(int threads, ServiceLimits limits, TokenAuth auth);
  // Waits until no face job is queued or running: a job of a call that
  // ended stops at its next token check.
  ~MesherService() override;

  // SIGTERM: new calls are refused from now on; calls in flight go on until
  // `cancel_at`, when gRPC cancels them (and the log says the shutdown did).
  void start_draining(std::chrono::system_clock::time_point cancel_at);
  std::uint32_t active_calls() const { return admission_.calls(); }
  // True once no face job is queued or running; false if some still is
  // after `bound`.
  bool wait_idle(std::chrono::milliseconds bound);

 private:
  using MeshStream = grpc::ServerSplitStreamer<grpc::ByteBuffer, v1::MeshEvent>;
  using StatsStream = grpc::ServerUnaryStreamer<grpc::ByteBuffer, v1::ServerStats>;
  struct CallState;

  grpc::Status mesh_surface(grpc::ServerContext* context, MeshStream* stream);
  grpc::Status get_stats(grpc::ServerContext* context, StatsStream* stream);
  // Everything from the token to the summary; *job_id is set once known.
  absl::Status mesh(grpc::ServerContext* context, MeshStream* stream, std::string* job_id,
                    std::chrono::steady_clock::time_point start);
  // Streams the faces as the jobs finish; the first error stops the call.
  absl::Status stream_faces(grpc::ServerContext* context, MeshStream* stream, CallState& state,
                            const std::string& job_id, std::chrono::steady_clock::time_point start);
  void enqueue_faces(const std::shared_ptr<CallState>& state);
  // Why a cancelled call ended: its deadline, the shutdown or the client.
  absl::Status cancellation(const grpc::ServerContext& context) const;
  // prepare_surface for the call, stopped by the call's cancel as its face
  // jobs are (through `cancel`); the cause's status when cancelled.
  absl::StatusOr<std::shared_ptr<const PreparedSurface>> prepare_watched(grpc::ServerContext& context,
                                                                         CoreRequest& core, CancelToken& cancel);
  std::string next_job_id() { return "job-" + std::to_string(next_job_.fetch_add(1)); }

  // The face workers: `workers_` TBB worker threads, all of them free to join
  // pool_ (no slot reserved for an application thread: only workers run the
  // enqueued face jobs, the gRPC threads never join). The global limit is
  // raised to match, or TBB's default (cores - 1 workers) caps it.
  int workers_;
  tbb::global_control parallelism_;
  tbb::task_arena pool_;
  ServiceLimits limits_;
  RequestLimits request_limits_;
  TokenAuth auth_;
  AdmissionControl admission_;
  ServerStats stats_;
  std::atomic<std::uint64_t> next_job_{1};
  std::atomic<std::chrono::system_clock::rep> cancel_at_{0};  // set by start_draining
  // Face jobs enqueued and not finished, so that the service outlives them.
  std::mutex jobs_mutex_;
  std::condition_variable jobs_done_;
  std::int64_t jobs_ = 0;
};

}  // namespace bicameral
