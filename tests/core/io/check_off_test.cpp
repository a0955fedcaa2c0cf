// check_off, the OFF pre-check: the text handed back in the layout
// OpenMesh reads (keyword, counts, body on their own lines, comments
// dropped), the variants OpenMesh reads accepted, and every refusal
// InvalidArgument with its whole message naming the line.
#include "core/io/check_off.h"

#include <gtest/gtest.h>

#include <string>

namespace bicameral {
namespace {

void expect_refused(const std::string& text, const std::string& message) {
  const absl::StatusOr<std::string> r = check_off(text);
  ASSERT_FALSE(r.ok()) << message;
  EXPECT_EQ(r.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(r.status().message(), message);
}

constexpr char kBody[] = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

TEST(CheckOff, TheTextIsReLaidOutForOpenMesh) {
  // Counts on the keyword line, comments and blank lines between: each
  // gets its own line, comments go, body lines keep their position or
  // their count and indices (a face's colour goes, a vertex's comment too).
  const std::string in = "# made by hand\nOFF 3 1 3\n\n# the vertices\n0 0 0\n1 0 0  # x\n0 1 0\n3 0 1 2 255 0 0\n";
  EXPECT_EQ(*check_off(in), "OFF\n3 1 3\n" + std::string(kBody));
  // Counts on their own line, no edge count, CRLF line ends.
  EXPECT_EQ(*check_off("OFF\r\n3 1\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"), "OFF\n3 1 0\n" + std::string(kBody));
}

TEST(CheckOff, TheVariantsOpenMeshReadsAreAccepted) {
  for (const char* keyword : {"OFF", "COFF", "NOFF", "STOFF", "CNOFF", "STCNOFF"}) {
    SCOPED_TRACE(keyword);
    const absl::StatusOr<std::string> r = check_off(std::string(keyword) + "\n3 1 0\n" + kBody);
    ASSERT_TRUE(r.ok()) << r.status();
    // Normals, colours and texture coordinates are not kept, so the text
    // handed on is plain OFF.
    EXPECT_EQ(*r, "OFF\n3 1 0\n" + std::string(kBody));
  }
  const absl::StatusOr<std::string> coloured = check_off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2\n");
  ASSERT_TRUE(coloured.ok()) << coloured.status();
  EXPECT_EQ(*coloured, "OFF\n3 1 0\n" + std::string(kBody));
  expect_refused(std::string("4OFF\n3 1 0\n") + kBody, "OFF variant '4OFF' is not supported");
  expect_refused(std::string("nOFF\n3 1 0\n") + kBody, "OFF variant 'nOFF' is not supported");
  expect_refused(std::string("OFF BINARY\n3 1 0\n") + kBody, "binary OFF is not supported");
  expect_refused(std::string("PLY\n3 1 0\n") + kBody, "not an OFF file: first token is 'PLY'");
}

TEST(CheckOff, AColourOpenMeshCannotParseDoesNotReachIt) {
  // fuzz_read_surface: a 25-digit "colour" after a face's indices left
  // OpenMesh's stream failed; it read the next face's vertex count as
  // garbage and pushed vertex handles until 1.6 GB were allocated.
  const std::string in = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 0111111111111111111111111\n3 0 2 3\n";
  EXPECT_EQ(*check_off(in), "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
}

TEST(CheckOff, HeaderAndCounts) {
  expect_refused("", "OFF input is empty");
  expect_refused("# only a comment\n", "OFF input has no header");
  expect_refused("OFF\n# nothing more\n", "OFF input ends after its header");
  expect_refused("OFF\n3\n", "OFF line 2: expected the counts '#vertices #faces [#edges]'");
  expect_refused("OFF\nthree 1 0\n", "OFF line 2: the counts are not integers");
  expect_refused("OFF 3 1 x\n", "OFF line 1: the counts are not integers");
  expect_refused(std::string("OFF\n2 1 0\n") + kBody, "OFF line 2: needs >= 3 vertices and >= 1 face, has 2 and 1");
  expect_refused(std::string("OFF\n3 0 0\n") + kBody, "OFF line 2: needs >= 3 vertices and >= 1 face, has 3 and 0");
  // A vertex line takes at least 6 bytes: 10 vertices cannot fit in 35.
  expect_refused("OFF\n10 1 0\n0 0 0\n0 0 0\n0 0 0\n0 0 0\n", "OFF line 2: counts 10 vertices, 1 faces do not fit in 35 bytes");
}

TEST(CheckOff, VertexAndFaceLines) {
  expect_refused("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "OFF line 4: a vertex needs 3 coordinates");
  expect_refused("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "OFF line 4: bad coordinate 'x'");
  expect_refused("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\nthree 0 1 2\n", "OFF line 6: a face must start with its vertex count");
  expect_refused("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "OFF line 6: a face has 2 vertices, needs >= 3");
  expect_refused("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "OFF line 6: vertex index '-1' is not in [0, 3)");
  expect_refused("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1.5\n", "OFF line 6: vertex index '1.5' is not in [0, 3)");
  // Line numbers count the comments the output drops.
  expect_refused("OFF\n3 1 0\n# c\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "OFF line 7: vertex index '3' is not in [0, 3)");
  expect_refused("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "OFF input ends after 4 of its 5 vertex and face lines");
}

}  // namespace
}  // namespace bicameral
