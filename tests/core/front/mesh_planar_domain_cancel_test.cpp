// File: mesh_planar_domain_cancel_test.cpp
// Cancellation latency of the front mesher (issue 8): a cancel from another
// thread, at any moment of a large run, must make mesh_planar_domain return
// Cancelled promptly. The domain is the 100 x 100 plate at size 0.08 (about
// 1.8M triangles), so each cancel lands in a different phase.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/front/mesh_planar_domain.h"
#include "tests/core/cancel_latency.h"
#include "tests/core/front/test_domains.h"

namespace bicameral {
namespace {

PlanarDomain big_plate() {
  PlanarDomain d;
  const UniformSizeField2 h(0.08);
  testing::add_polygon_loop(&d, {{0, 0}, {100, 0}, {100, 100}, {0, 100}}, h);
  return d;
}

TEST(MeshPlanarDomainCancel, ReturnsCancelledWithin100msInEveryPhase) {
  const PlanarDomain d = big_plate();
  for (int delay : {50, 100, 200, 400, 800, 1600}) {
    absl::Status st;
    const UniformSizeField2 h(0.08);
    const double ms = testing::cancel_latency_ms(
        delay, [&](const CancelToken* token) { return mesh_planar_domain(d, h, FrontOptions{}, token); }, &st);
    std::printf("[ figures  ] cancel after %4d ms: returned %.2f ms later (%s)\n", delay, ms,
                std::string(absl::StatusCodeToString(st.code())).c_str());
    if (ms < 0) continue;  // finished before the cancel (a fast machine): nothing to measure
    EXPECT_EQ(st.code(), absl::StatusCode::kCancelled) << "delay " << delay;
    EXPECT_LT(ms, 100.0) << "delay " << delay;
  }
}

}  // namespace
}  // namespace bicameral
