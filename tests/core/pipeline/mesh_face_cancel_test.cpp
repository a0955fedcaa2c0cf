// File: mesh_face_cancel_test.cpp
// Cancellation latency of a whole face job: a cancel from another thread at
// any moment must make mesh_face return promptly, whatever stage it is in
// (the face-piece cutting, the pieces, the chambers, smoothing, fidelity).
// The plate at size 0.08 (about 1.8M triangles) takes seconds, so each
// delay lands in a different stage. The server's promise (100 ms from a
// client's cancel to a free worker) rests on this.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/io/read_surface.h"
#include "core/pipeline/mesh_face.h"
#include "tests/core/cancel_latency.h"

namespace bicameral {
namespace {

TEST(MeshFaceCancel, ReturnsCancelledWithin100msInEveryStage) {
  auto surface = read_surface_file(std::string(BICAMERAL_TEST_DATA) + "/plate.msh");
  ASSERT_TRUE(surface.ok());
  SizingRequest sizing;
  sizing.global_size = 0.08;
  auto prepared = prepare_surface(*surface, sizing, {}, PipelineLimits{});
  ASSERT_TRUE(prepared.ok()) << prepared.status();
  for (int delay : {10, 40, 100, 250, 600, 1200, 2400}) {
    absl::Status st;
    const double ms = testing::cancel_latency_ms(
        delay, [&](const CancelToken* token) { return mesh_face(**prepared, 0, token); }, &st);
    std::printf("[ figures  ] cancel after %4d ms: returned %.2f ms later (%s)\n", delay, ms,
                std::string(absl::StatusCodeToString(st.code())).c_str());
    if (ms < 0) continue;  // finished before the cancel: nothing to measure
    EXPECT_EQ(st.code(), absl::StatusCode::kCancelled) << "delay " << delay;
    EXPECT_LT(ms, 100.0) << "delay " << delay;
  }
}

}  // namespace
}  // namespace bicameral
