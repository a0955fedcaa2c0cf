// File: cancel.h
// A cancellation token passed down from the caller (the gRPC call, the CLI).
// Meshing loops poll it; the core never sees a gRPC context.
#pragma once

#include <atomic>
#include <chrono>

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

 private:
  std::atomic<bool> cancelled_{false};
  Clock::time_point deadline_{};
  bool has_deadline_ = false;
};

}  // namespace bicameral
