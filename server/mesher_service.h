// File: mesher_service.h
// The bicameral.v1.Mesher service: translates the request, prepares the
// surface, schedules one job per face on the shared worker pool and streams
// each face as it finishes. No meshing logic lives here.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include <tbb/task_arena.h>

#include "bicameral/v1/mesher.grpc.pb.h"
#include "core/pipeline/prepared_surface.h"

namespace bicameral {

struct ServiceLimits {
  PipelineLimits pipeline;
  std::uint64_t max_message_bytes = 64ull << 20;
};

class MesherService final : public v1::Mesher::Service {
 public:
  // @param[in] threads  workers of the face pool shared by all calls (0 = all cores)
  MesherService(int threads, ServiceLimits limits);

  grpc::Status MeshSurface(grpc::ServerContext* context, const v1::MeshRequest* request,
                           grpc::ServerWriter<v1::MeshEvent>* writer) override;

  // Calls in flight (for logs and the drain on shutdown).
  int active_calls() const { return active_calls_.load(); }

 private:
  tbb::task_arena pool_;
  ServiceLimits limits_;
  std::atomic<int> active_calls_{0};
  std::atomic<std::uint64_t> next_job_{1};
};

}  // namespace bicameral
