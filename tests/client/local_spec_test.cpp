// --local SPEC: every option once, each mistake quoted.
#include "client/cli/local_spec.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

TEST(LocalSpec, ParsesAFullSpec) {
  auto c = parse_local_spec("face@1,2,0:size=0.5,radius=5,dir=1,0,0,layers=fibonacci:6,ref=3");
  ASSERT_TRUE(c.ok()) << c.status();
  EXPECT_EQ(c->kind(), v1::SOURCE_KIND_FACE_POINT);
  EXPECT_EQ(c->local_size(), 0.5);
  EXPECT_EQ(c->radius(), 5);
  EXPECT_EQ(c->direction().x(), 1);
  EXPECT_EQ(c->layers().count(), 6u);
  EXPECT_EQ(c->topology_ref(), 3);
}

TEST(LocalSpec, AKeyGivenTwiceIsRefusedNotOverwritten) {
  for (const char* spec : {"vertex@0,0,0:size=1,radius=2,size=3", "edge@5,0,0:size=1,radius=2,radius=4",
                           "face@1,1,0:size=1,radius=2,dir=1,0,0,dir=0,1,0"}) {
    const auto c = parse_local_spec(spec);
    EXPECT_EQ(c.status().code(), absl::StatusCode::kInvalidArgument) << spec;
    EXPECT_NE(c.status().message().find(std::string("--local ") + spec + ": "), std::string::npos) << c.status();
    EXPECT_NE(c.status().message().find("is given twice"), std::string::npos) << c.status();
  }
}

TEST(LocalSpec, ANegativeRefIsRefused) {
  const auto c = parse_local_spec("face@1,1,0:size=1,radius=2,ref=-1");
  EXPECT_EQ(c.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(c.status().message().find("ref='-1' is not a whole number >= 0"), std::string::npos) << c.status();
}

}  // namespace
}  // namespace bicameral
