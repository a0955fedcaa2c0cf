// File: mesh_planar_domain_cancel_test.cpp
// Cancellation latency of the front mesher (issue 8): a cancel from another
// thread, at any moment of a large run, must make mesh_planar_domain return
// Cancelled promptly. The domain is the 100 x 100 plate at size 0.08 (about
// 1.8M triangles), so each cancel lands in a different phase.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "core/front/mesh_planar_domain.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

using Clock = std::chrono::steady_clock;

PlanarDomain big_plate() {
  PlanarDomain d;
  const UniformSizeField2 h(0.08);
  testing::add_polygon_loop(&d, {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, h);
  return d;
}

// Runs the mesher, cancels after delay_ms, returns the milliseconds between
// the cancel and the mesher's return (negative if it finished first).
double cancel_latency_ms(const PlanarDomain& d, int delay_ms, absl::Status* status) {
  const UniformSizeField2 h(0.08);
  CancelToken token;
  Clock::time_point returned;
  std::thread worker([&] {
    const absl::StatusOr<TriMesh2> m = mesh_planar_domain(d, h, FrontOptions{}, &token);
    returned = Clock::now();
    *status = m.status();
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  const Clock::time_point cancelled = Clock::now();
  token.cancel();
  worker.join();
  return std::chrono::duration<double, std::milli>(returned - cancelled).count();
}

TEST(MeshPlanarDomainCancel, ReturnsCancelledWithin100msInEveryPhase) {
  const PlanarDomain d = big_plate();
  for (int delay : {50, 100, 200, 400, 800, 1600}) {
    absl::Status st;
    const double ms = cancel_latency_ms(d, delay, &st);
    std::printf("[ figures  ] cancel after %4d ms: returned %.2f ms later (%s)\n", delay, ms,
                std::string(absl::StatusCodeToString(st.code())).c_str());
    if (ms < 0) continue;  // finished before the cancel (a fast machine): nothing to measure
    EXPECT_EQ(st.code(), absl::StatusCode::kCancelled) << "delay " << delay;
    EXPECT_LT(ms, 100.0) << "delay " << delay;
  }
}

}  // namespace
}  // namespace bicameral
