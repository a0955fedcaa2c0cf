// File: cancel_latency.h
// How promptly a long call heeds its cancel token: the call runs on a worker
// thread, the token is cancelled after a delay, and the time from the cancel
// to the call's return is measured.
#pragma once

#include <chrono>
#include <thread>

#include "absl/status/status.h"
#include "core/mesh/cancel.h"

namespace bicameral::testing {

// Runs `call(token)` (it returns something with a status()), cancels the
// token after delay_ms and returns the milliseconds between the cancel and
// the call's return (negative if it finished first); *status is its status.
template <class Call>
double cancel_latency_ms(int delay_ms, Call call, absl::Status* status) {
  using Clock = std::chrono::steady_clock;
  CancelToken token;
  Clock::time_point returned;
  std::thread worker([&] {
    const auto result = call(&token);
    returned = Clock::now();
    *status = result.status();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  const Clock::time_point cancelled = Clock::now();
  token.cancel();
  worker.join();
  return std::chrono::duration<double, std::milli>(returned - cancelled).count();
}

}  // namespace bicameral::testing
