// Tests of the binary MSH 4.1 reader: Gmsh's own binary file reads as its
// ASCII twin, our binary writer round-trips, and malformed bytes (every
// truncation, flipped bytes, absurd counts, the other byte order) are
// errors, never crashes.
#include "core/io/read_msh_binary.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "core/io/file_bytes.h"
#include "core/io/read_msh.h"
#include "core/io/write_msh.h"

namespace bicameral {
namespace {

MshWriteOptions binary_msh() {
  MshWriteOptions o;
  o.binary = true;
  return o;
}

using ::testing::HasSubstr;

std::string sample(const std::string& name) {
  absl::StatusOr<std::string> bytes = read_file_bytes(std::string(BICAMERAL_TEST_DATA) + "/" + name);
  EXPECT_TRUE(bytes.ok()) << bytes.status();
  return bytes.ok() ? *bytes : std::string();
}

void expect_same_surface(const Surface& a, const Surface& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]) << "node " << i;
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_EQ(a.face_ids, b.face_ids);
  EXPECT_EQ(a.corner_hints, b.corner_hints);
}

std::vector<FaceMesh> quad_and_triangles() {
  FaceMesh q;
  q.face_id = 3;
  q.element_type = ElementType::kQuad;
  q.node_ids = {1000, 1001, 1002, 1003};
  q.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  q.elements = {0, 1, 2, 3};
  q.zones = {Zone::kChamber};
  FaceMesh t;
  t.face_id = 4;
  t.node_ids = {1001, 7'000'000'000'000, 7'000'000'000'001, 1002};
  t.nodes = {Vec3(1, 0, 0), Vec3(2, 0, 0.25), Vec3(2, 1, 0.5), Vec3(1, 1, 0)};
  t.elements = {0, 1, 2, 0, 2, 3};
  t.zones = {Zone::kResidual, Zone::kResidual};
  return {q, t};
}

TEST(ReadMshBinary, GmshsBinaryPlateReadsAsItsAsciiTwin) {
  const std::string binary = sample("plate_binary.msh");
  ASSERT_TRUE(is_binary_msh41(binary));
  ASSERT_FALSE(is_binary_msh41(sample("plate.msh")));
  absl::StatusOr<Surface> from_binary = read_msh41(binary);
  ASSERT_TRUE(from_binary.ok()) << from_binary.status();
  absl::StatusOr<Surface> from_ascii = read_msh41(sample("plate.msh"));
  ASSERT_TRUE(from_ascii.ok()) << from_ascii.status();
  EXPECT_GT(from_binary->triangles.size(), 100u);
  EXPECT_EQ(from_binary->corner_hints.size(), 4u);
  expect_same_surface(*from_binary, *from_ascii);
}

TEST(ReadMshBinary, OurBinaryWriterRoundTripsLikeOurAsciiWriter) {
  std::ostringstream ascii, binary;
  ASSERT_TRUE(write_msh41(quad_and_triangles(), ascii).ok());
  ASSERT_TRUE(write_msh41(quad_and_triangles(), binary, binary_msh()).ok());
  EXPECT_THAT(binary.str(), HasSubstr("$MeshFormat\n4.1 1 8\n"));
  EXPECT_THAT(binary.str(), HasSubstr("\n$EndElementData\n"));
  absl::StatusOr<Surface> a = read_msh41(ascii.str());
  absl::StatusOr<Surface> b = read_msh41(binary.str());
  ASSERT_TRUE(a.ok()) << a.status();
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(b->nodes.size(), 6u);      // the two shared ids once
  EXPECT_EQ(b->triangles.size(), 4u);  // the quad split in two
  EXPECT_EQ(b->face_ids, (std::vector<int>{3, 3, 4, 4}));
  expect_same_surface(*a, *b);
}

TEST(ReadMshBinary, EveryTruncationIsAnErrorAndNeverACrash) {
  std::ostringstream binary;
  ASSERT_TRUE(write_msh41(quad_and_triangles(), binary, binary_msh()).ok());
  const std::string bytes = binary.str();
  // Up to the end of $Elements: after it, only the zone view is lost.
  const std::size_t elements_end = bytes.find("$EndElements\n") + 12;
  for (std::size_t n = 0; n < elements_end; ++n) {
    const absl::StatusOr<Surface> s = read_msh41(bytes.substr(0, n));
    EXPECT_FALSE(s.ok()) << "prefix of " << n << " bytes";
    if (!s.ok()) {
      EXPECT_NE(s.status().code(), absl::StatusCode::kInternal);
    }
  }
}

TEST(ReadMshBinary, FlippedBytesGiveASurfaceOrAnErrorNeverACrash) {
  std::ostringstream binary;
  ASSERT_TRUE(write_msh41(quad_and_triangles(), binary, binary_msh()).ok());
  const std::string bytes = binary.str();
  int errors = 0;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    for (unsigned char flip : {0x01, 0x80, 0xff}) {
      std::string bad = bytes;
      bad[i] = static_cast<char>(static_cast<unsigned char>(bad[i]) ^ flip);
      const absl::StatusOr<Surface> s = read_msh41(bad);
      if (!s.ok()) {
        ++errors;
        EXPECT_NE(s.status().code(), absl::StatusCode::kInternal);
      } else {
        EXPECT_FALSE(s->triangles.empty());
      }
    }
  }
  EXPECT_GT(errors, 100);
}

TEST(ReadMshBinary, CountsBeyondTheFileAndTheOtherByteOrderAreRefused) {
  std::ostringstream binary;
  ASSERT_TRUE(write_msh41(quad_and_triangles(), binary, binary_msh()).ok());
  const std::string bytes = binary.str();
  // The node count of $Nodes (its second size_t) set to 2^60.
  std::string huge = bytes;
  const std::size_t nodes = huge.find("$Nodes\n") + 7 + 8;
  const std::uint64_t big = std::uint64_t{1} << 60;
  huge.replace(nodes, 8, std::string(reinterpret_cast<const char*>(&big), 8));
  absl::StatusOr<Surface> s = read_msh41(huge);
  EXPECT_EQ(s.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("does not fit in the"));

  std::string swapped = bytes;
  const std::size_t one = swapped.find("4.1 1 8\n") + 8;
  swapped.replace(one, 4, std::string("\0\0\0\1", 4));
  s = read_msh41(swapped);
  EXPECT_EQ(s.status().code(), absl::StatusCode::kUnimplemented);

  std::string size4 = bytes;
  size4.replace(size4.find("4.1 1 8\n"), 8, "4.1 1 4\n");
  s = read_msh41(size4);
  EXPECT_EQ(s.status().code(), absl::StatusCode::kUnimplemented);
  EXPECT_THAT(std::string(s.status().message()), HasSubstr("data size 4"));
}

}  // namespace
}  // namespace bicameral
