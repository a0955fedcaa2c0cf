// Admission control: refuses at once past each limit and gives the capacity
// back when a ticket ends.
#include "server/admission.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

TEST(AdmissionControl, CallLimitRefusesTheNextCallUntilOneEnds) {
  AdmissionControl admission({2, 100, 1000});
  auto a = admission.admit(0, 10);
  auto b = admission.admit(0, 10);
  ASSERT_TRUE(a.ok() && b.ok());
  auto c = admission.admit(0, 10);
  EXPECT_EQ(c.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(c.status().message().find("--max_calls"), std::string::npos);
  { auto released = std::move(*a); }
  EXPECT_TRUE(admission.admit(0, 10).ok());
}

TEST(AdmissionControl, FaceAndByteLimits) {
  AdmissionControl admission({10, 100, 1000});
  auto big = admission.admit(0, 900);
  ASSERT_TRUE(big.ok());
  auto too_many_bytes = admission.admit(0, 200);
  EXPECT_EQ(too_many_bytes.status().code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(too_many_bytes.status().message().find("--max_inflight_mb"), std::string::npos);
  ASSERT_TRUE(big->add_faces(80).ok());
  auto other = admission.admit(0, 10);
  ASSERT_TRUE(other.ok());
  const absl::Status st = other->add_faces(30);
  EXPECT_EQ(st.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(st.message().find("--max_inflight_faces"), std::string::npos);
  EXPECT_EQ(admission.faces(), 80u);
  { auto done = std::move(*big); }
  EXPECT_EQ(admission.faces(), 0u);
  EXPECT_EQ(admission.calls(), 1u);
}

// Calls are admitted before their message is read; the bytes count once read.
TEST(AdmissionControl, BytesAddedAfterAdmissionCountAgainstTheByteLimit) {
  AdmissionControl admission({10, 100, 1000});
  auto a = admission.admit(0, 0);
  auto b = admission.admit(0, 0);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_TRUE(a->add_bytes(700).ok());
  const absl::Status st = b->add_bytes(400);
  EXPECT_EQ(st.code(), absl::StatusCode::kResourceExhausted);
  EXPECT_NE(st.message().find("--max_inflight_mb"), std::string::npos);
  EXPECT_TRUE(b->add_bytes(300).ok());
  { auto done = std::move(*a); }
  EXPECT_TRUE(admission.admit(0, 700).ok());
}

}  // namespace
}  // namespace bicameral
