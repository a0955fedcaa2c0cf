// File: check_stl.cpp
// See check_stl.h. Binary STL: 80-byte header, uint32 little-endian count n,
// then n records of 50 bytes. ASCII STL starts with "solid"; some binary
// writers also start their header with "solid", so the size test comes first.
#include "core/io/check_stl.h"

#include <cstdint>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_format.h"

namespace bicameral {

namespace {

constexpr std::uint64_t kHeaderBytes = 84;
constexpr std::uint64_t kRecordBytes = 50;

std::uint64_t read_count(absl::string_view bytes) {
  std::uint64_t n = 0;
  for (int i = 3; i >= 0; --i) n = (n << 8) | static_cast<unsigned char>(bytes[80 + i]);
  return n;
}

}  // namespace

absl::StatusOr<StlEncoding> check_stl(absl::string_view bytes) {
  const absl::string_view text = absl::StripLeadingAsciiWhitespace(bytes);
  if (text.empty()) return absl::InvalidArgumentError("STL input is empty");
  const bool says_solid = absl::StartsWithIgnoreCase(text, "solid");
  if (bytes.size() >= kHeaderBytes) {
    const std::uint64_t n = read_count(bytes);
    const std::uint64_t needed = kHeaderBytes + kRecordBytes * n;
    if (needed == bytes.size() || (!says_solid && needed < bytes.size())) {
      if (n == 0) return absl::InvalidArgumentError("binary STL has 0 triangles");
      return StlEncoding::kBinary;
    }
    if (!says_solid) {
      return absl::InvalidArgumentError(absl::StrFormat(
          "binary STL header says %d triangles (%d bytes) but the input has %d bytes", n, needed,
          bytes.size()));
    }
  } else if (!says_solid) {
    return absl::InvalidArgumentError(absl::StrFormat(
        "input is neither ASCII STL (no 'solid') nor binary STL (%d bytes, under 84)", bytes.size()));
  }
  // OpenMesh's ASCII reader is line-based and tolerant; a file without any
  // facet is caught afterwards by the "no faces" check.
  if (!absl::StrContains(text, "vertex")) {
    return absl::InvalidArgumentError("ASCII STL has no 'vertex' lines");
  }
  return StlEncoding::kAscii;
}

}  // namespace bicameral
