// File: admission.h
// Admission control for the shared face pool: a call is admitted only if
// its faces and bytes fit under the configured in-flight limits; otherwise
// it is refused at once with RESOURCE_EXHAUSTED, so that overload never
// turns into an unbounded backlog. The ticket gives the capacity back.
#pragma once

#include <cstdint>
#include <mutex>

#include "absl/status/statusor.h"

namespace bicameral {

struct AdmissionLimits {
  std::uint32_t max_calls = 64;
  std::uint64_t max_faces = 100'000;       // face jobs queued or running, all calls
  std::uint64_t max_bytes = 2ull << 30;    // request bytes held by calls in flight
};

class AdmissionControl {
 public:
  class Ticket {
   public:
    Ticket() = default;
    Ticket(AdmissionControl* owner, std::uint64_t faces, std::uint64_t bytes)
        : owner_(owner), faces_(faces), bytes_(bytes) {}
    Ticket(Ticket&& other) noexcept { *this = std::move(other); }
    Ticket& operator=(Ticket&& other) noexcept;
    ~Ticket();
    // A call is admitted before its message is read (so that a refused call
    // costs no memory): its bytes are added once read, its faces once the
    // surface is prepared. ResourceExhausted when they do not fit.
    absl::Status add_bytes(std::uint64_t bytes);
    absl::Status add_faces(std::uint64_t faces);

   private:
    AdmissionControl* owner_ = nullptr;
    std::uint64_t faces_ = 0, bytes_ = 0;
  };

  explicit AdmissionControl(AdmissionLimits limits) : limits_(limits) {}

  // @return a ticket, or ResourceExhausted naming the limit that is full.
  absl::StatusOr<Ticket> admit(std::uint64_t faces, std::uint64_t bytes);

  std::uint32_t calls() const;
  std::uint64_t faces() const;
  const AdmissionLimits& limits() const { return limits_; }

 private:
  void release(std::uint64_t faces, std::uint64_t bytes);
  absl::Status reserve(std::uint64_t faces, std::uint64_t bytes);
  absl::Status fits(std::uint64_t faces, std::uint64_t bytes) const;

  const AdmissionLimits limits_;
  mutable std::mutex mutex_;
  std::uint32_t calls_ = 0;
  std::uint64_t faces_ = 0, bytes_ = 0;
};

}  // namespace bicameral
