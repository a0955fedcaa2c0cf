// Tests of write_obj: counts parsed back, one group per face, shared nodes
// once, and the file read back by our own OBJ import.
#include "core/io/write_obj.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "core/io/read_surface.h"

namespace bicameral {
namespace {

std::vector<FaceMesh> two_faces() {
  FaceMesh a;
  a.face_id = 1;
  a.node_ids = {7, 8, 9};
  a.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0)};
  a.elements = {0, 1, 2};
  FaceMesh b;
  b.face_id = 2;
  b.node_ids = {7, 9, 6};
  b.nodes = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  b.elements = {0, 1, 2};
  return {a, b};
}

TEST(WriteObj, GroupsPerFaceAndSharedNodesOnce) {
  std::ostringstream out;
  ASSERT_TRUE(write_obj(two_faces(), out).ok());
  std::istringstream in(out.str());
  std::string line;
  int vertices = 0, faces = 0;
  std::vector<std::string> groups;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) ++vertices;
    if (line.rfind("f ", 0) == 0) ++faces;
    if (line.rfind("g ", 0) == 0) groups.push_back(line.substr(2));
  }
  EXPECT_EQ(vertices, 4);
  EXPECT_EQ(faces, 2);
  EXPECT_EQ(groups, (std::vector<std::string>{"face_1", "face_2"}));

  absl::StatusOr<Surface> s = read_surface_bytes(out.str(), "obj");
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->nodes.size(), 4u);
  EXPECT_EQ(s->triangles.size(), 2u);
}

TEST(WriteObj, RejectsInconsistentInput) {
  std::vector<FaceMesh> f = two_faces();
  f[1].elements[2] = -1;
  std::ostringstream out;
  const absl::Status s = write_obj(f, out);
  EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(s.message()), ::testing::HasSubstr("faces[1].elements[2] = -1"));
}

}  // namespace
}  // namespace bicameral
