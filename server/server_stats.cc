// File: server_stats.cc
#include "server/server_stats.h"

#include <algorithm>

namespace bicameral {

ServerStats::ServerStats()
    : bounds_{0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 30, 60, 300}, counts_(bounds_.size() + 1, 0) {}

void ServerStats::record_latency(double seconds) {
  const auto bucket = std::lower_bound(bounds_.begin(), bounds_.end(), seconds) - bounds_.begin();
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_[bucket];
}

void ServerStats::to_proto(std::uint32_t active_calls, v1::ServerStats* out) const {
  out->set_calls_started(calls_started.load());
  out->set_calls_succeeded(calls_succeeded.load());
  out->set_calls_failed(calls_failed.load());
  out->set_calls_rejected(calls_rejected.load());
  out->set_calls_cancelled(calls_cancelled.load());
  out->set_active_calls(active_calls);
  out->set_queued_faces(static_cast<std::uint32_t>(std::max<std::int64_t>(0, queued_faces.load())));
  out->set_running_faces(static_cast<std::uint32_t>(std::max<std::int64_t>(0, running_faces.load())));
  out->set_faces_meshed(faces_meshed.load());
  out->set_elements_meshed(elements_meshed.load());
  out->set_draining(draining.load());
  for (double b : bounds_) out->add_latency_bounds(b);
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto c : counts_) out->add_latency_counts(c);
}

}  // namespace bicameral
