// File: admission.cc
#include "server/admission.h"

#include "absl/strings/str_format.h"

namespace bicameral {

AdmissionControl::Ticket& AdmissionControl::Ticket::operator=(Ticket&& other) noexcept {
  if (this != &other) {
    if (owner_) owner_->release(faces_, bytes_);
    owner_ = other.owner_;
    faces_ = other.faces_;
    bytes_ = other.bytes_;
    other.owner_ = nullptr;
  }
  return *this;
}

AdmissionControl::Ticket::~Ticket() {
  if (owner_) owner_->release(faces_, bytes_);
}

absl::Status AdmissionControl::Ticket::add_faces(std::uint64_t faces) {
  if (!owner_) return absl::InternalError("add_faces on an empty ticket");
  absl::Status st = owner_->reserve(faces, 0);
  if (st.ok()) faces_ += faces;
  return st;
}

absl::Status AdmissionControl::Ticket::add_bytes(std::uint64_t bytes) {
  if (!owner_) return absl::InternalError("add_bytes on an empty ticket");
  absl::Status st = owner_->reserve(0, bytes);
  if (st.ok()) bytes_ += bytes;
  return st;
}

// With the mutex held.
absl::Status AdmissionControl::fits(std::uint64_t faces, std::uint64_t bytes) const {
  if (faces_ + faces > limits_.max_faces)
    return absl::ResourceExhaustedError(absl::StrFormat(
        "server busy: %d face jobs in flight and this call adds %d (limit %d, --max_inflight_faces); retry later",
        faces_, faces, limits_.max_faces));
  if (bytes_ + bytes > limits_.max_bytes)
    return absl::ResourceExhaustedError(absl::StrFormat(
        "server busy: %d request bytes in flight and this call adds %d (limit %d, --max_inflight_mb); retry later",
        bytes_, bytes, limits_.max_bytes));
  return absl::OkStatus();
}

absl::Status AdmissionControl::reserve(std::uint64_t faces, std::uint64_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (absl::Status st = fits(faces, bytes); !st.ok()) return st;
  faces_ += faces;
  bytes_ += bytes;
  return absl::OkStatus();
}

absl::StatusOr<AdmissionControl::Ticket> AdmissionControl::admit(std::uint64_t faces, std::uint64_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (calls_ + 1 > limits_.max_calls)
    return absl::ResourceExhaustedError(
        absl::StrFormat("server busy: %d calls in flight (the limit, --max_calls); retry later", calls_));
  if (absl::Status st = fits(faces, bytes); !st.ok()) return st;
  ++calls_;
  faces_ += faces;
  bytes_ += bytes;
  return Ticket(this, faces, bytes);
}

void AdmissionControl::release(std::uint64_t faces, std::uint64_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  --calls_;
  faces_ -= faces;
  bytes_ -= bytes;
}

std::uint32_t AdmissionControl::calls() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return calls_;
}

std::uint64_t AdmissionControl::faces() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return faces_;
}

}  // namespace bicameral
