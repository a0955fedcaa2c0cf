// File: cancel.h
// A cancellation token passed down from the caller (the gRPC call, the CLI).
// Meshing loops poll it; the core never sees a gRPC context. The same loops
// count their work on it, so the caller can tell how far a long face is.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>

#include "absl/status/status.h"

namespace bicameral {

class CancelToken {
 public:
  using Clock = std::chrono::steady_clock;

  CancelToken() = default;
  explicit CancelToken(Clock::time_point deadline) : deadline_(deadline), has_deadline_(true) {}

  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }

  // OK, CANCELLED or DEADLINE_EXCEEDED. Cheap enough for a meshing loop.
  absl::Status check() const {
    if (cancelled_.load(std::memory_order_relaxed)) return absl::CancelledError("the call was cancelled");
    if (has_deadline_ && Clock::now() > deadline_) return absl::DeadlineExceededError("the call's deadline passed");
    return absl::OkStatus();
  }

  // Work done so far by every job holding this token, counted where the
  // long loops poll the token: a point per node the front mesher inserts
  // (core/front/frontal_insertion.cpp) and per node a smoothing call covers
  // (core/smooth/smooth_mesh.cpp). Only grows; read it from any thread.
  void add_progress(std::uint64_t points) const { progress_.fetch_add(points, std::memory_order_relaxed); }
  std::uint64_t progress() const { return progress_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> cancelled_{false};
  mutable std::atomic<std::uint64_t> progress_{0};
  Clock::time_point deadline_{};
  bool has_deadline_ = false;
};

// A token's status, OK for no token: what a stage polls between its steps.
inline absl::Status poll(const CancelToken* cancel) { return cancel != nullptr ? cancel->check() : absl::OkStatus(); }

}  // namespace bicameral
