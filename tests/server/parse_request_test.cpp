// A request that does not parse is the caller's INVALID_ARGUMENT, naming the
// field where the bytes stop parsing.
#include "server/parse_request.h"

#include <gtest/gtest.h>

#include "bicameral/v1/mesher.pb.h"

namespace bicameral {
namespace {

grpc::ByteBuffer buffer_of(const std::string& bytes) {
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

v1::MeshRequest valid() {
  v1::MeshRequest r;
  r.set_request_id("id");
  for (double c : {0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 0.0}) r.mutable_surface()->add_coordinates(c);
  for (unsigned v : {0u, 1u, 2u}) r.mutable_surface()->add_triangles(v);
  r.mutable_sizing()->set_global_size(0.5);
  return r;
}

TEST(ParseRequest, ParsesAValidMessage) {
  grpc::ByteBuffer bytes = buffer_of(valid().SerializeAsString());
  v1::MeshRequest out;
  ASSERT_TRUE(parse_request(&bytes, &out).ok());
  EXPECT_EQ(out.surface().coordinates_size(), 9);
}

TEST(ParseRequest, ATruncatedMessageNamesTheFieldItEndsIn) {
  const std::string whole = valid().SerializeAsString();
  grpc::ByteBuffer bytes = buffer_of(whole.substr(0, whole.size() - 12));  // inside surface
  v1::MeshRequest out;
  const absl::Status st = parse_request(&bytes, &out);
  EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(st.message().find("the request is not a valid bicameral.v1.MeshRequest"), std::string::npos) << st;
  EXPECT_NE(st.message().find("field surface (2)"), std::string::npos) << st;
}

TEST(ParseRequest, WhereParsingFailsOpensNestedMessagesAndPackedArrays) {
  const auto& type = *v1::MeshRequest::descriptor();
  EXPECT_EQ(where_parsing_fails(valid().SerializeAsString(), type), "");
  // Field 2 (surface), 4 bytes long, holding field 1 (coordinates) packed with 2 bytes: not a multiple of 8.
  const std::string packed("\x12\x04\x0a\x02\x00\x00", 6);
  EXPECT_EQ(where_parsing_fails(packed, type),
            "field surface (2) > field coordinates (1) at byte 2: 2 bytes of packed values, not a multiple of 8");
  const std::string no_tag("\x00", 1);
  EXPECT_EQ(where_parsing_fails(no_tag, type), "at byte 0: no valid field tag");
  const std::string long_length("\x0a\x7f" "abc", 5);  // request_id announces 127 bytes
  EXPECT_EQ(where_parsing_fails(long_length, type),
            "field request_id (1) at byte 0: its length (127 bytes) runs past the end of the message");
}

}  // namespace
}  // namespace bicameral
