// check_ply, the PLY pre-check: what the header says (format, counts, an
// integer face_id and its type), the whole body walked in ASCII and both
// binary byte orders, and every refusal InvalidArgument with its whole
// message, so that OpenMesh never sizes anything from a lying header.
#include "core/io/check_ply.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

namespace bicameral {
namespace {

void expect_refused(const std::string& bytes, const std::string& message) {
  const absl::StatusOr<PlyInfo> r = check_ply(bytes);
  ASSERT_FALSE(r.ok()) << message;
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(), message);
}

std::string header(const std::string& format, const std::string& face_props, int vertices = 3, int faces = 1) {
  return "ply\nformat " + format + " 1.0\ncomment test\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) + "\n" +
         face_props + "end_header\n";
}

constexpr char kList[] = "property list uchar int vertex_indices\n";
const std::string kAsciiVertices = "0 0 0\n1 0 0\n0 1 0\n";

TEST(CheckPly, AsciiHeaderCountsAndFaceId) {
  absl::StatusOr<PlyInfo> info = check_ply(header("ascii", std::string(kList) + "property ushort face_id\n") +
                                           kAsciiVertices + "3 0 1 2 7\n");
  ASSERT_TRUE(info.ok()) << info.status();
  EXPECT_FALSE(info->binary);
  EXPECT_EQ(info->vertex_count, 3u);
  EXPECT_EQ(info->face_count, 1u);
  EXPECT_TRUE(info->has_face_id);
  EXPECT_EQ(info->face_id_type, "ushort");
  // A float face_id is not an id; vertex_index is the list's other name.
  info = check_ply(header("ascii", "property list uchar uint vertex_index\nproperty float face_id\n") + kAsciiVertices +
                   "3 0 1 2 7.5\n");
  ASSERT_TRUE(info.ok()) << info.status();
  EXPECT_FALSE(info->has_face_id);
  EXPECT_TRUE(info->face_id_type.empty());
}

// Appends v as `bytes` bytes in the given order.
void put(std::string& b, std::uint64_t v, int bytes, bool big) {
  for (int i = 0; i < bytes; ++i) {
    const int shift = 8 * (big ? bytes - 1 - i : i);
    b.push_back(static_cast<char>((v >> shift) & 0xff));
  }
}

std::string binary_triangle(bool big, std::int8_t last_index) {
  std::string b = header(big ? "binary_big_endian" : "binary_little_endian",
                         "property list uchar char vertex_indices\nproperty int face_id\n");
  const float coords[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (float f : coords) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    put(b, u, 4, big);
  }
  put(b, 3, 1, big);
  put(b, 0, 1, big), put(b, 1, 1, big), put(b, static_cast<std::uint8_t>(last_index), 1, big);
  put(b, 42, 4, big);
  return b;
}

TEST(CheckPly, BinaryBodiesAreWalkedInEitherByteOrder) {
  for (const bool big : {false, true}) {
    SCOPED_TRACE(big);
    const absl::StatusOr<PlyInfo> info = check_ply(binary_triangle(big, 2));
    ASSERT_TRUE(info.ok()) << info.status();
    EXPECT_TRUE(info->binary);
    EXPECT_TRUE(info->has_face_id);
    EXPECT_EQ(info->face_id_type, "int");
    // A signed index byte 0xff is -1 (sign-extended), not 255.
    expect_refused(binary_triangle(big, -1), "PLY face 0: vertex index -1 is not in [0, 3)");
    // One byte short.
    std::string cut = binary_triangle(big, 2);
    cut.pop_back();
    expect_refused(cut, "PLY body ends or has a bad value in element 'face' record 0 of 1");
  }
}

TEST(CheckPly, HeaderLines) {
  expect_refused("", "PLY input is empty");
  expect_refused("plyx\nformat ascii 1.0\n", "not a PLY file: the first line is not 'ply'");
  expect_refused("ply\nformat ascii 1.0\nelement vertex 3\n", "PLY header has no 'end_header'");
  expect_refused("ply\nformat ascii 1.0\nfoo bar\nend_header\n", "PLY header line 3: unknown keyword 'foo'");
  expect_refused("ply\nformat\nend_header\n", "PLY header line 2: format line without a format");
  expect_refused("ply\nformat binary_middle_endian 1.0\nend_header\n", "PLY header line 2: unknown format 'binary_middle_endian'");
  expect_refused("ply\nformat ascii 1.0\nproperty float x\nend_header\n", "PLY header line 3: property before any element");
  expect_refused("ply\nformat ascii 1.0\nelement vertex many\nend_header\n", "PLY header line 3: expected 'element NAME COUNT'");
  expect_refused("ply\nformat ascii 1.0\nelement vertex 3\nproperty quad x\nend_header\n",
                 "PLY header line 4: unknown property type");
  expect_refused("ply\nformat ascii 1.0\nelement vertex 3\nproperty float\nend_header\n",
                 "PLY header line 4: expected 'property TYPE NAME' or 'property list CTYPE TYPE NAME'");
  expect_refused(header("ascii", "property list float int vertex_indices\n"), "PLY header line 9: bad list count type");
}

TEST(CheckPly, ElementsTheSurfaceNeeds) {
  expect_refused("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n3 0 1 2\n",
                 "PLY has no vertex element");
  expect_refused("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nend_header\n",
                 "PLY vertex element lacks x, y or z");
  expect_refused(header("ascii", "property list uchar int corners\n") + kAsciiVertices + "3 0 1 2\n",
                 "PLY has no face element with a vertex_indices list");
  expect_refused(header("ascii", kList, 3, 0) + kAsciiVertices, "PLY has 0 faces");
}

TEST(CheckPly, BodiesThatDoNotFitTheirCounts) {
  // ASCII values take at least two bytes each.
  expect_refused(header("ascii", kList, 1000) + kAsciiVertices + "3 0 1 2\n",
                 "PLY element 'vertex' count 1000 does not fit in the 26 body bytes");
  expect_refused(header("ascii", kList) + kAsciiVertices + "3 0 1\n",
                 "PLY body ends or has a bad value in element 'face' record 0 of 1");
  // A short vertex line shifts every value after it: the face reads a count of 0.
  expect_refused(header("ascii", kList) + "0 0 0\n1 0 0\n0 1\n3 0 1 2\n", "PLY face 0 has 0 vertices, needs >= 3");
  expect_refused(header("ascii", kList) + "0 0 0\n1 0 0\n0 x 0\n3 0 1 2\n",
                 "PLY body ends or has a bad value in element 'vertex' record 2 of 3");
  expect_refused(header("ascii", kList) + kAsciiVertices + "2 0 1\n", "PLY face 0 has 2 vertices, needs >= 3");
  expect_refused(header("ascii", kList) + kAsciiVertices + "3 0 1 3\n", "PLY face 0: vertex index 3 is not in [0, 3)");
  expect_refused(header("ascii", kList) + kAsciiVertices + "99 0 1 2\n",
                 "PLY element 'face' record 0: list length 99 does not fit the input");
}

// An ASCII face index that is not an integer ("1.5") passed the check when
// it lay in [0, #vertices): values are read as doubles and only their range
// was tested. OpenMesh then reads the token as an int and the
// rest of it as the next value, so the surface silently differs from the
// file: with four vertices and the faces "3 0 1 2" and "3 1 3.5 2",
// read_surface_bytes returns the triangles (0 1 2) and (1 3 0). The header
// promises that every face index names a vertex; "1.5" names none.
TEST(CheckPly, ANonIntegerFaceIndexIsRefused) {
  const absl::StatusOr<PlyInfo> r = check_ply(header("ascii", kList) + kAsciiVertices + "3 0 1 1.5\n");
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("1.5"), absl::string_view::npos) << r.status();
}

}  // namespace
}  // namespace bicameral
