// File: server_stats.h
// Process-wide counters and a call-latency histogram, reported by the
// GetStats RPC. Updated from handler threads; cheap (atomics, one mutex for
// the histogram).
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <vector>

#include "bicameral/v1/mesher.pb.h"

namespace bicameral {

class ServerStats {
 public:
  ServerStats();

  std::atomic<std::uint64_t> calls_started{0}, calls_succeeded{0}, calls_failed{0}, calls_rejected{0},
      calls_cancelled{0}, faces_meshed{0}, elements_meshed{0};
  std::atomic<std::int64_t> queued_faces{0}, running_faces{0};
  std::atomic<bool> draining{false};

  void record_latency(double seconds);
  void to_proto(std::uint32_t active_calls, v1::ServerStats* out) const;

 private:
  std::vector<double> bounds_;  // bucket upper bounds, seconds; the last bucket is open
  mutable std::mutex mutex_;
  std::vector<std::uint64_t> counts_;
};

}  // namespace bicameral
