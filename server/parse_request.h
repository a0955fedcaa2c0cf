// File: parse_request.h
// A request message from the raw bytes of a call. gRPC's own parsing fails
// a call whose bytes do not parse with INTERNAL and no message; these bytes
// are the caller's mistake, so they are INVALID_ARGUMENT here, saying where
// they stop parsing.
#pragma once

#include <string>

#include <google/protobuf/message.h>
#include <grpcpp/support/byte_buffer.h>

#include "absl/status/status.h"

namespace bicameral {

// Parses `bytes` into `out`; InvalidArgument "the request is not a valid
// <type>: ..." naming the first field (by path and byte offset) that does not
// parse, when they are not a valid message of out's type.
absl::Status parse_request(grpc::ByteBuffer* bytes, google::protobuf::Message* out);

// Where `bytes` stop parsing as `type`, e.g. "field surface (2) > field
// coordinates (1) at byte 17: its length runs past the end"; empty if the
// walk of the wire format finds no fault.
std::string where_parsing_fails(const std::string& bytes, const google::protobuf::Descriptor& type);

}  // namespace bicameral
