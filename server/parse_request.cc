// File: parse_request.cc
#include "server/parse_request.h"

#include <vector>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/wire_format_lite.h>
#include <grpcpp/support/proto_buffer_reader.h>

#include "absl/strings/str_format.h"

namespace bicameral {
namespace {

using google::protobuf::Descriptor;
using google::protobuf::FieldDescriptor;
using google::protobuf::internal::WireFormatLite;

constexpr int kMaxDepth = 16;

std::string field_name(const FieldDescriptor* field, int number) {
  return field ? absl::StrFormat("field %s (%d)", field->name(), number) : absl::StrFormat("field %d", number);
}

// Walks the fields of one message at `base` bytes into the request.
std::string walk(const std::string& bytes, std::size_t base, const Descriptor& type, int depth) {
  google::protobuf::io::CodedInputStream in(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            static_cast<int>(bytes.size()));
  while (static_cast<std::size_t>(in.CurrentPosition()) < bytes.size()) {
    const std::size_t at = base + static_cast<std::size_t>(in.CurrentPosition());
    const std::uint32_t tag = in.ReadTag();
    if (tag == 0 || WireFormatLite::GetTagFieldNumber(tag) == 0)
      return absl::StrFormat("at byte %d: no valid field tag", at);
    const int number = WireFormatLite::GetTagFieldNumber(tag);
    const FieldDescriptor* field = type.FindFieldByNumber(number);
    const std::string name = field_name(field, number);
    if (WireFormatLite::GetTagWireType(tag) != WireFormatLite::WIRETYPE_LENGTH_DELIMITED) {
      if (!WireFormatLite::SkipField(&in, tag)) return absl::StrFormat("%s at byte %d: cut short or malformed", name, at);
      continue;
    }
    std::uint32_t length = 0;
    if (!in.ReadVarint32(&length)) return absl::StrFormat("%s at byte %d: its length is cut short", name, at);
    const std::size_t inner_at = base + static_cast<std::size_t>(in.CurrentPosition());
    std::string inner;
    if (!in.ReadString(&inner, static_cast<int>(length)))
      return absl::StrFormat("%s at byte %d: its length (%d bytes) runs past the end of the message", name, at, length);
    if (!field) continue;
    if (field->type() == FieldDescriptor::TYPE_MESSAGE && depth < kMaxDepth) {
      const std::string deeper = walk(inner, inner_at, *field->message_type(), depth + 1);
      if (!deeper.empty()) return name + " > " + deeper;
    } else if (field->is_packable()) {  // packed repeated scalars
      const int width = field->type() == FieldDescriptor::TYPE_DOUBLE || field->type() == FieldDescriptor::TYPE_FIXED64 ||
                                field->type() == FieldDescriptor::TYPE_SFIXED64
                            ? 8
                        : field->type() == FieldDescriptor::TYPE_FLOAT || field->type() == FieldDescriptor::TYPE_FIXED32 ||
                                field->type() == FieldDescriptor::TYPE_SFIXED32
                            ? 4
                            : 0;
      if (width > 0 && length % width != 0)
        return absl::StrFormat("%s at byte %d: %d bytes of packed values, not a multiple of %d", name, at, length, width);
      if (width == 0) {
        google::protobuf::io::CodedInputStream values(reinterpret_cast<const std::uint8_t*>(inner.data()),
                                                      static_cast<int>(inner.size()));
        std::uint64_t value;
        while (values.CurrentPosition() < static_cast<int>(inner.size()))
          if (!values.ReadVarint64(&value))
            return absl::StrFormat("%s at byte %d: a packed value is cut short", name, inner_at + values.CurrentPosition());
      }
    } else if (field->type() == FieldDescriptor::TYPE_STRING &&
               !WireFormatLite::VerifyUtf8String(inner.data(), static_cast<int>(inner.size()), WireFormatLite::PARSE,
                                                 field->full_name().c_str())) {
      return absl::StrFormat("%s at byte %d: the string is not valid UTF-8", name, at);
    }
  }
  return "";
}

}  // namespace

std::string where_parsing_fails(const std::string& bytes, const Descriptor& type) { return walk(bytes, 0, type, 0); }

absl::Status parse_request(grpc::ByteBuffer* bytes, google::protobuf::Message* out) {
  {
    grpc::ProtoBufferReader reader(bytes);
    if (out->ParseFromZeroCopyStream(&reader)) return absl::OkStatus();
  }
  std::vector<grpc::Slice> slices;
  std::string flat;
  if (bytes->Dump(&slices).ok())
    for (const grpc::Slice& s : slices) flat.append(reinterpret_cast<const char*>(s.begin()), s.size());
  std::string where = where_parsing_fails(flat, *out->GetDescriptor());
  if (where.empty()) where = "a value is out of its field's range";
  return absl::InvalidArgumentError(absl::StrFormat(
      "the request is not a valid %s: its %d bytes do not parse as one (%s); send a message serialized from "
      "proto/bicameral/v1/mesher.proto",
      out->GetDescriptor()->full_name(), flat.size(), where));
}

}  // namespace bicameral
